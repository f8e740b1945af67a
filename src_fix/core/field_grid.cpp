// Legacy VTK STRUCTURED_POINTS reader and trilinear sampling (docs/field.md).
#include "field_grid.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace vf {

namespace {

[[noreturn]] void fail(const std::string &file, const std::string &what)
{
  throw std::runtime_error("field file " + file + ": " + what);
}

// next non-empty header line (binary blocks are followed by a newline)
bool next_line(std::istream &in, std::string &line)
{
  while (std::getline(in, line)) {
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    if (!line.empty()) return true;
  }
  return false;
}

std::string num(double v)
{
  std::ostringstream m;
  m << v;
  return m.str();
}

int type_size(const std::string &t)
{
  if (t == "float") return 4;
  if (t == "double") return 8;
  return 0;
}

// decode value k of raw data of sz bytes per value (4: float, 8: double); big = big-endian
double decode(const std::vector<unsigned char> &raw, int sz, long k, bool big)
{
  const unsigned char *p = &raw[(size_t) k * sz];
  uint64_t w = 0;
  for (int b = 0; b < sz; b++) w = (w << 8) | p[big ? b : sz - 1 - b];
  if (sz == 4) {
    const uint32_t w4 = (uint32_t) w;
    float f;
    std::memcpy(&f, &w4, 4);
    return f;
  }
  double d;
  std::memcpy(&d, &w, 8);
  return d;
}

// A physical value of a gas state (m/s, kg/m^3, Pa s, 1/s) is 0 or of magnitude 1e-150..1e150
// (doubles; 1e-30..1e30 for floats). Byte-swapped data decodes mostly to subnormals (1e-320)
// or to huge or NaN values.
bool plausible(double v, int sz)
{
  const double a = std::fabs(v), lim = sz == 4 ? 1e30 : 1e150;
  return v == 0.0 || (a > 1.0 / lim && a < lim);
}

}    // namespace

void FieldGrid::read_vtk(const std::string &filename)
{
  path = filename;
  std::ifstream in(filename, std::ios::binary | std::ios::ate);
  if (!in) fail(filename, "cannot open (missing file or no permission)");
  const double file_bytes = (double) in.tellg();
  in.seekg(0);

  std::string line;
  if (!next_line(in, line) || line.rfind("# vtk DataFile Version", 0) != 0)
    fail(filename, "not a legacy VTK file (first line must be '# vtk DataFile Version x.y')");
  if (!std::getline(in, line)) fail(filename, "truncated header (no title line)");
  if (!next_line(in, line)) fail(filename, "truncated header (no BINARY/ASCII line)");
  if (line != "BINARY")
    fail(filename, "data must be BINARY (write it with vortexfiber.field), got '" + line + "'");
  if (!next_line(in, line) || line != "DATASET STRUCTURED_POINTS")
    fail(filename, "dataset must be STRUCTURED_POINTS, got '" + line + "'");

  bool have_dims = false, have_org = false, have_sp = false;
  long npts = -1;
  while (npts < 0) {
    if (!next_line(in, line)) fail(filename, "truncated header (no POINT_DATA line)");
    std::istringstream ss(line);
    std::string key;
    ss >> key;
    if (key == "DIMENSIONS") {
      ss >> n[0] >> n[1] >> n[2];
      if (!ss || n[0] < 2 || n[1] < 2 || n[2] < 2)
        fail(filename, "DIMENSIONS must be three integers >= 2, got '" + line + "'");
      // the velocity alone needs 3 floats per point: refuse a grid the file cannot hold
      // before anything is allocated (and before n[0] n[1] n[2] can overflow)
      const double need = 12.0 * n[0] * n[1] * n[2];
      if (need > file_bytes) {
        std::ostringstream m;
        m << "DIMENSIONS " << n[0] << " " << n[1] << " " << n[2] << " give "
          << (double) n[0] * n[1] * n[2] << " grid points, whose velocity alone needs at least "
          << need << " bytes, but the file has " << file_bytes
          << " bytes (wrong DIMENSIONS or truncated file)";
        fail(filename, m.str());
      }
      have_dims = true;
    } else if (key == "ORIGIN") {
      ss >> origin[0] >> origin[1] >> origin[2];
      if (!ss) fail(filename, "bad ORIGIN line '" + line + "'");
      have_org = true;
    } else if (key == "SPACING" || key == "ASPECT_RATIO") {
      ss >> spacing[0] >> spacing[1] >> spacing[2];
      if (!ss || !(spacing[0] > 0.0) || !(spacing[1] > 0.0) || !(spacing[2] > 0.0))
        fail(filename, "SPACING must be three numbers > 0, got '" + line + "'");
      have_sp = true;
    } else if (key == "POINT_DATA") {
      ss >> npts;
      if (!ss || npts < 0) fail(filename, "bad POINT_DATA line '" + line + "'");
    } else {
      fail(filename, "unexpected header line '" + line + "'");
    }
  }
  if (!have_dims || !have_org || !have_sp)
    fail(filename, "header needs DIMENSIONS, ORIGIN and SPACING before POINT_DATA");
  if (npts != npoints())
    fail(filename, "POINT_DATA " + std::to_string(npts) + " does not match DIMENSIONS (" +
                       std::to_string(npoints()) + " points)");

  bool have_vel = false;
  auto point = [&](long k, int ncomp) {    // "(i, j, k)" of value k
    const long p = k / ncomp;
    const long i = p % n[0], j = (p / n[0]) % n[1], kk = p / n[0] / n[1];
    return "(" + std::to_string(i) + ", " + std::to_string(j) + ", " + std::to_string(kk) + ")";
  };
  auto store = [&](const std::string &name, int ncomp, std::vector<double> &data) {
    // density and viscosity must be > 0: 1/mu and Re_p = rho D V / mu enter every drag law
    const bool positive = name == "density" || name == "viscosity";
    for (long k = 0; k < (long) data.size(); k++) {
      if (!std::isfinite(data[k]))
        fail(filename, "array " + name + " has a NaN or Inf value at grid point " +
                           point(k, ncomp));
      if (positive && !(data[k] > 0.0)) {
        fail(filename, "array " + name + " must be > 0 everywhere, has " + num(data[k]) +
                           " at grid point " + point(k, ncomp));
      }
    }
    auto need = [&](int c) {
      if (ncomp != c)
        fail(filename, "array " + name + " must have " + std::to_string(c) +
                           " components, has " + std::to_string(ncomp));
    };
    if (name == "velocity") { need(3); vel.swap(data); have_vel = true; }
    else if (name == "density") { need(1); rho.swap(data); has_density = true; }
    else if (name == "viscosity") { need(1); mu.swap(data); has_viscosity = true; }
    else if (name == "omega") { need(3); omg.swap(data); has_omega = true; }
    else if (name == "mask") { need(1); msk.swap(data); has_mask = true; }
    else if (name == "k" && keep_turbulence) { need(1); tke.swap(data); has_k = true; }
    else if (name == "epsilon" && keep_turbulence) { need(1); eps.swap(data); has_epsilon = true; }
    // other arrays (pressure, nut, ...; k and epsilon without dispersion) are read and ignored
  };

  auto read_array = [&](const std::string &name, int ncomp, long ntuples, const std::string &t) {
    if (!type_size(t)) fail(filename, "array " + name + " has type '" + t + "': use float or double");
    if (ntuples != npts)
      fail(filename, "array " + name + " has " + std::to_string(ntuples) +
                         " values per component, the grid has " + std::to_string(npts));
    const int sz = type_size(t);
    const long count = ntuples * ncomp;
    const double left = file_bytes - (double) in.tellg();
    if ((double) count * sz > left)
      fail(filename, "truncated data in array " + name + " (needs " + num((double) count * sz) +
                         " bytes, " + num(left) + " left)");
    std::vector<unsigned char> raw((size_t) count * sz);
    in.read(reinterpret_cast<char *>(raw.data()), (std::streamsize) raw.size());
    if (in.gcount() != (std::streamsize) raw.size())
      fail(filename, "truncated data in array " + name);
    std::vector<double> data(count);
    for (long k = 0; k < count; k++) data[k] = decode(raw, sz, k, true);
    if (name == "velocity" || name == "density" || name == "viscosity" || name == "omega" ||
        name == "mask" || (keep_turbulence && (name == "k" || name == "epsilon"))) {
      // legacy VTK binary data is big-endian; refuse data that only make sense byte-swapped
      long bad = -1;
      for (long k = 0; k < count && bad < 0; k++)
        if (!plausible(data[k], sz)) bad = k;
      if (bad >= 0) {
        bool swapped_ok = true;
        for (long k = 0; k < count && swapped_ok; k++)
          swapped_ok = plausible(decode(raw, sz, k, false), sz);
        if (swapped_ok) {
          std::ostringstream m;
          m << "array " << name << " is little-endian: read big-endian (as legacy VTK binary "
            << "must be) it has " << data[bad] << " at grid point " << point(bad, ncomp)
            << ", byte-swapped " << decode(raw, sz, bad, false)
            << ". Rewrite the grid big-endian (vortexfiber.field writes it so)";
          fail(filename, m.str());
        }
      }
    }
    store(name, ncomp, data);
  };

  while (next_line(in, line)) {
    std::istringstream ss(line);
    std::string key, name, t;
    ss >> key >> name >> t;
    if (key == "VECTORS") {
      read_array(name, 3, npts, t);
    } else if (key == "SCALARS") {
      int nc = 1;
      if (!(ss >> nc)) nc = 1;
      if (nc < 1 || nc > 4) fail(filename, "SCALARS " + name + " has bad component count");
      if (!next_line(in, line) || line.rfind("LOOKUP_TABLE", 0) != 0)
        fail(filename, "SCALARS " + name + " must be followed by LOOKUP_TABLE");
      read_array(name, nc, npts, t);
    } else if (key == "FIELD") {
      int narr = 0;
      std::istringstream fs(line);
      std::string f, fname;
      fs >> f >> fname >> narr;
      for (int a = 0; a < narr; a++) {
        if (!next_line(in, line)) fail(filename, "truncated FIELD block");
        std::istringstream as(line);
        std::string an, at;
        int nc = 0;
        long nt = 0;
        as >> an >> nc >> nt >> at;
        if (!as || nc < 1) fail(filename, "bad FIELD array line '" + line + "'");
        read_array(an, nc, nt, at);
      }
    } else if (key == "METADATA" || key == "INFORMATION" || key == "NAME" || key == "DATA") {
      continue;    // VTK metadata lines: ignored
    } else {
      fail(filename, "unexpected line '" + line + "' in point data");
    }
  }
  if (!have_vel) fail(filename, "no 'velocity' array (3 components) in the point data");
  if (!has_omega) derive_omega();
  pack();
}

void FieldGrid::pack()
{
  const long np = npoints();
  rec.assign((size_t) REC * np, 0.0);
  for (long p = 0; p < np; p++) {
    double *r = &rec[(size_t) REC * p];
    for (int d = 0; d < 3; d++) {
      r[RU + d] = vel[3 * p + d];
      r[RO + d] = omg[3 * p + d];
    }
    if (has_density) r[RRHO] = rho[p];
    if (has_viscosity) r[RMU] = mu[p];
    if (has_mask) r[RMASK] = msk[p];
  }
  for (int m = 0; m < 8; m++)
    corner[m] = REC * index(m & 1, (m >> 1) & 1, (m >> 2) & 1);
  std::vector<double>().swap(vel);
  std::vector<double>().swap(msk);
  std::vector<double>().swap(omg);
  std::vector<double>().swap(rho);
  std::vector<double>().swap(mu);
}

void FieldGrid::check_turbulence() const
{
  for (int a = 0; a < 2; a++) {
    const std::string name = a == 0 ? "k" : "epsilon";
    if (!(a == 0 ? has_k : has_epsilon))
      fail(path, "no '" + name + "' array (1 component) in the point data: turbulent "
                     "dispersion needs the k and epsilon of the CFD solution");
    const std::vector<double> &v = a == 0 ? tke : eps;
    for (long p = 0; p < (long) v.size(); p++) {
      const bool fluid = !has_mask || rec[(size_t) REC * p + RMASK] >= 0.5;
      const bool bad = v[p] < 0.0 || (a == 1 && fluid && !(v[p] > 0.0));
      if (bad) {
        const long i = p % n[0], j = (p / n[0]) % n[1], kk = p / n[0] / n[1];
        fail(path, "array " + name + " must be " +
                       (a == 0 ? std::string(">= 0") : std::string("> 0 in the fluid and >= 0 in walls")) +
                       ", has " + num(v[p]) + " at grid point (" + std::to_string(i) + ", " +
                       std::to_string(j) + ", " + std::to_string(kk) + ")" +
                       (fluid ? "" : " (a masked point)"));
      }
    }
  }
}

void FieldGrid::derive_omega()
{
  omg.assign(3 * npoints(), 0.0);
  // du_c/dx_d at point (i,j,k)
  auto deriv = [&](int i, int j, int k, int c, int d) {
    int lo[3] = {i, j, k}, hi[3] = {i, j, k};
    const int p = lo[d];
    double w;
    if (p == 0) { hi[d] = 1; w = 1.0; }
    else if (p == n[d] - 1) { lo[d] = p - 1; w = 1.0; }
    else { lo[d] = p - 1; hi[d] = p + 1; w = 2.0; }
    return (vel[3 * index(hi[0], hi[1], hi[2]) + c] - vel[3 * index(lo[0], lo[1], lo[2]) + c]) /
        (w * spacing[d]);
  };
  for (int k = 0; k < n[2]; k++)
    for (int j = 0; j < n[1]; j++)
      for (int i = 0; i < n[0]; i++) {
        double *o = &omg[3 * index(i, j, k)];
        o[0] = 0.5 * (deriv(i, j, k, 2, 1) - deriv(i, j, k, 1, 2));
        o[1] = 0.5 * (deriv(i, j, k, 0, 2) - deriv(i, j, k, 2, 0));
        o[2] = 0.5 * (deriv(i, j, k, 1, 0) - deriv(i, j, k, 0, 1));
      }
  has_omega = true;
}

void FieldGrid::bounds(double lo[3], double hi[3]) const
{
  for (int d = 0; d < 3; d++) {
    lo[d] = origin[d];
    hi[d] = origin[d] + (n[d] - 1) * spacing[d];
  }
}

bool FieldGrid::sample(const double x[3], FieldSample &s) const
{
  long base = 0;
  double t[3];
  for (int d = 0; d < 3; d++) {
    const double q = (x[d] - origin[d]) / spacing[d];
    if (!(q >= -1e-9 && q <= (n[d] - 1) + 1e-9)) return false;    // also rejects NaN
    int i = (int) q;    // floor: q > -1 here, and a negative q is clamped to cell 0 below
    if (i < 0) i = 0;
    if (i > n[d] - 2) i = n[d] - 2;
    t[d] = q - i;
    base += i * (d == 0 ? 1L : d == 1 ? (long) n[0] : (long) n[0] * n[1]);
  }
  // trilinear weights of the 8 cell corners (seed section 2.3: linear interpolation)
  double w[8];
  for (int m = 0; m < 8; m++) {
    const int a = m & 1, b = (m >> 1) & 1, e = (m >> 2) & 1;
    w[m] = (a ? t[0] : 1.0 - t[0]) * (b ? t[1] : 1.0 - t[1]) * (e ? t[2] : 1.0 - t[2]);
  }
  // one record per corner; every value summed over the corners in the same order (w0 r0 + w1
  // r1 + ..., the order of a plain loop), two values at a time where the compiler allows
  const double *r0 = &rec[(size_t) REC * base];
  double acc[REC];
#if defined(__GNUC__)
  typedef double pair __attribute__((vector_size(16)));
  pair sum[REC / 2];
  for (int c = 0; c < REC / 2; c++) sum[c] = pair{0.0, 0.0};
  for (int m = 0; m < 8; m++) {
    const pair wm = {w[m], w[m]};
    const double *r = r0 + corner[m];
    for (int c = 0; c < REC / 2; c++) {
      pair v;
      std::memcpy(&v, r + 2 * c, sizeof v);
      sum[c] += wm * v;
    }
  }
  std::memcpy(acc, sum, sizeof acc);
#else
  for (int c = 0; c < REC; c++) acc[c] = 0.0;
  for (int m = 0; m < 8; m++)
    for (int c = 0; c < REC; c++) acc[c] += w[m] * r0[corner[m] + c];
#endif
  for (int d = 0; d < 3; d++) {
    s.u[d] = acc[RU + d];
    s.omega[d] = acc[RO + d];
  }
  s.rho = acc[RRHO];
  s.mu = acc[RMU];
  s.mask = has_mask ? acc[RMASK] : 1.0;
  s.k = s.eps = 0.0;
  if (has_k && has_epsilon)    // turbulence only when kept (dispersion): no cost otherwise
    for (int m = 0; m < 8; m++) {
      const long p = base + corner[m] / REC;
      s.k += w[m] * tke[p];
      s.eps += w[m] * eps[p];
    }
  return true;
}

}    // namespace vf
