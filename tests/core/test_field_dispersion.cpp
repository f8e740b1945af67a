// Core unit tests of the flow-field grid (src_fix/core/field_grid.*) and the turbulent
// dispersion (src_fix/core/dispersion.*):
//  - trilinear sampling reproduces a trilinear field u = A x + b + c xyz exactly (1e-12 of |u|),
//    and Omega = curl(u)/2 of a linear field exactly (one-sided differences at the faces too:
//    1e-12); points outside the box are refused and leave the sample untouched;
//  - a legacy VTK file written here (big-endian doubles) reads back bit-exact; a missing file,
//    a little-endian file and a NaN are refused with a message naming the file and the cause;
//  - the random walk: uniforms in (0,1) with mean 1/2 and variance 1/12, normals with mean 0 and
//    variance 1 (2e5 draws: within 5 standard errors), the fluctuation's per-component variance
//    2k/3, pure functions of their key; T_L = C_L k/eps, L_e = C_mu^(3/4) k^(3/2)/eps, lifetime
//    2 T_L or exponential with mean T_L (5 standard errors), the crossing time
//    -tau ln(1 - L_e/(tau |V|)) (1e-14) and infinite where the eddy holds the bead.
#include "check.h"
#include "dispersion.h"
#include "field_grid.h"
#include "vec3.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <stdexcept>
#include <string>
#include <vector>

using namespace vf;
using vf_test::uniform;

namespace {

const double A[3][3] = {{0.3, -1.2, 0.7}, {2.0, 0.1, -0.4}, {-0.5, 0.9, 0.2}};
const double B[3] = {1.0, -2.0, 0.5}, C[3] = {0.02, -0.01, 0.03};

void field_at(const double x[3], double u[3], bool trilinear_term)
{
  for (int r = 0; r < 3; r++) {
    u[r] = B[r] + A[r][0] * x[0] + A[r][1] * x[1] + A[r][2] * x[2];
    if (trilinear_term) u[r] += C[r] * x[0] * x[1] * x[2];
  }
}

// big-endian bytes of a double
void put_be(std::ofstream &out, double v)
{
  uint64_t w;
  std::memcpy(&w, &v, 8);
  for (int b = 7; b >= 0; b--) out.put((char) ((w >> (8 * b)) & 0xff));
}

// the grid of field_at, written as a legacy VTK file (big-endian doubles) and read back
FieldGrid make_grid(bool trilinear_term, const int dims[3], const double org[3], const double h[3])
{
  const std::string path = "core_test_sampling.vtk";
  {
    std::ofstream out(path, std::ios::binary);
    out << std::setprecision(17) << "# vtk DataFile Version 3.0\nsampling test\nBINARY\n"
        << "DATASET STRUCTURED_POINTS\nDIMENSIONS " << dims[0] << " " << dims[1] << " " << dims[2]
        << "\nORIGIN " << org[0] << " " << org[1] << " " << org[2] << "\nSPACING " << h[0] << " "
        << h[1] << " " << h[2] << "\nPOINT_DATA " << dims[0] * dims[1] * dims[2]
        << "\nVECTORS velocity double\n";
    for (int k = 0; k < dims[2]; k++)
      for (int j = 0; j < dims[1]; j++)
        for (int i = 0; i < dims[0]; i++) {
          const double x[3] = {org[0] + i * h[0], org[1] + j * h[1], org[2] + k * h[2]};
          double u[3];
          field_at(x, u, trilinear_term);
          for (double c : u) put_be(out, c);
        }
    out << "\n";
  }
  FieldGrid g;
  g.read_vtk(path);
  std::remove(path.c_str());
  return g;
}

void test_sampling()
{
  const int dims[3] = {5, 4, 6};
  const double org[3] = {-1.0, 0.5, 2.0}, h[3] = {0.5, 0.25, 0.4};
  for (bool tri : {false, true}) {
    const FieldGrid g = make_grid(tri, dims, org, h);
    double lo[3], hi[3];
    g.bounds(lo, hi);
    for (int d = 0; d < 3; d++) CHECK_REL(hi[d], org[d] + (dims[d] - 1) * h[d], 1e-15);
    for (int rep = 0; rep < 200; rep++) {
      double x[3], u[3];
      for (int d = 0; d < 3; d++) x[d] = uniform(lo[d], hi[d]);
      if (rep == 0) for (int d = 0; d < 3; d++) x[d] = hi[d];    // the far corner
      FieldSample s;
      CHECK(g.sample(x, s));
      field_at(x, u, tri);
      for (int d = 0; d < 3; d++) CHECK_CLOSE(s.u[d], u[d], 1e-12, len3(u));
      CHECK(s.mask == 1.0 && s.rho == 0.0 && s.mu == 0.0);
      if (!tri) {
        // Omega = curl(u)/2 of the linear field
        const double om[3] = {0.5 * (A[2][1] - A[1][2]), 0.5 * (A[0][2] - A[2][0]), 0.5 * (A[1][0] - A[0][1])};
        for (int d = 0; d < 3; d++) CHECK_CLOSE(s.omega[d], om[d], 1e-12, len3(om));
      }
    }
    // outside: refused, sample untouched
    FieldSample s;
    s.u[0] = 42.0;
    const double out1[3] = {lo[0] - 1e-6, lo[1], lo[2]}, out2[3] = {lo[0], hi[1] + 1e-3, lo[2]};
    const double nan3[3] = {NAN, lo[1], lo[2]};
    CHECK(!g.sample(out1, s) && !g.sample(out2, s) && !g.sample(nan3, s) && s.u[0] == 42.0);
  }
}

void put_le(std::ofstream &out, double v)
{
  uint64_t w;
  std::memcpy(&w, &v, 8);
  for (int b = 0; b < 8; b++) out.put((char) ((w >> (8 * b)) & 0xff));
}

std::vector<double> write_vtk(const std::string &path, bool little, bool nan)
{
  const int n[3] = {3, 2, 2};
  std::ofstream out(path, std::ios::binary);
  out << "# vtk DataFile Version 3.0\ntest field\nBINARY\nDATASET STRUCTURED_POINTS\n"
      << "DIMENSIONS 3 2 2\nORIGIN 0 0 0\nSPACING 0.1 0.2 0.3\nPOINT_DATA 12\n"
      << "VECTORS velocity double\n";
  std::vector<double> vel;
  for (int p = 0; p < n[0] * n[1] * n[2]; p++)
    for (int c = 0; c < 3; c++) vel.push_back(1.5 + 0.37 * p - 2.1 * c + 1e-3 * p * c);
  if (nan) vel[7] = NAN;
  for (double v : vel) little ? put_le(out, v) : put_be(out, v);
  out << "\nSCALARS density double 1\nLOOKUP_TABLE default\n";
  for (int p = 0; p < 12; p++) little ? put_le(out, 1.2) : put_be(out, 1.2);
  out << "\n";
  return vel;
}

bool throws_with(const std::string &path, const char *what)
{
  try {
    FieldGrid g;
    g.read_vtk(path);
  } catch (const std::runtime_error &e) {
    const std::string m = e.what();
    const bool ok = m.find(path) != std::string::npos && m.find(what) != std::string::npos;
    if (!ok) std::printf("  message: %s\n", e.what());
    return ok;
  }
  return false;
}

void test_vtk()
{
  const std::string path = "core_test_field.vtk";
  const std::vector<double> vel = write_vtk(path, false, false);
  FieldGrid g;
  g.read_vtk(path);
  CHECK(g.n[0] == 3 && g.n[1] == 2 && g.n[2] == 2 && g.has_density && !g.has_viscosity);
  CHECK(g.spacing[0] == 0.1 && g.spacing[1] == 0.2 && g.spacing[2] == 0.3);
  // grid point (2, 1, 1) = 11: exact
  const double x[3] = {0.2, 0.2, 0.3};
  FieldSample s;
  CHECK(g.sample(x, s));
  for (int c = 0; c < 3; c++) CHECK(s.u[c] == vel[3 * 11 + c]);
  CHECK(s.rho == 1.2);
  write_vtk(path, true, false);
  CHECK(throws_with(path, "little-endian"));
  write_vtk(path, false, true);
  CHECK(throws_with(path, "NaN"));
  std::remove(path.c_str());
  CHECK(throws_with("no_such_dir/none.vtk", "cannot open"));
}

void test_dispersion()
{
  const int N = 200000;
  double su = 0, su2 = 0, sn = 0, sn2 = 0;
  int outside = 0;
  for (int i = 0; i < N; i++) {
    const double u = drw_uniform(7, (uint64_t) i, 3, 1);
    const double z = drw_normal(7, (uint64_t) i, 3, 1);
    outside += !(u > 0.0 && u < 1.0);
    su += u, su2 += u * u, sn += z, sn2 += z * z;
  }
  CHECK(outside == 0);
  const double mu = su / N, vu = su2 / N - mu * mu, mn = sn / N, vn = sn2 / N - mn * mn;
  CHECK_ABS(mu, 0.5, 5.0 * std::sqrt(1.0 / 12.0 / N));
  CHECK_ABS(vu, 1.0 / 12.0, 5.0 * std::sqrt(1.0 / 180.0 / N));    // sd of the sample variance: sqrt((mu4 - sigma^4)/N), mu4 - sigma^4 = 1/180
  CHECK_ABS(mn, 0.0, 5.0 / std::sqrt((double) N));
  CHECK_ABS(vn, 1.0, 5.0 * std::sqrt(2.0 / N));
  // pure functions of the key; different keys differ
  CHECK(drw_normal(1, 2, 3, 4) == drw_normal(1, 2, 3, 4));
  CHECK(drw_uniform(1, 2, 3, 4) != drw_uniform(1, 2, 4, 4) && drw_uniform(1, 2, 3, 4) != drw_uniform(2, 2, 3, 4));

  DrwParams p;
  p.seed = 11;
  const double k = 2.5, eps = 40.0;
  // fluctuation: per-component variance 2k/3
  double s2[3] = {0, 0, 0};
  const int M = 50000;
  for (int i = 0; i < M; i++) {
    double up[3];
    drw_fluctuation(p, (uint64_t) i, 0, k, up);
    for (int d = 0; d < 3; d++) s2[d] += up[d] * up[d];
  }
  for (int d = 0; d < 3; d++) CHECK_ABS(s2[d] / M, 2.0 * k / 3.0, 5.0 * 2.0 * k / 3.0 * std::sqrt(2.0 / M));
  double up[3];
  drw_fluctuation(p, 5, 0, 0.0, up);
  CHECK(up[0] == 0.0 && up[1] == 0.0 && up[2] == 0.0);
  // scales
  const double TL = 0.15 * k / eps, Le = std::pow(0.09, 0.75) * std::pow(k, 1.5) / eps;
  CHECK_REL(drw_time_scale(p, k, eps), TL, 1e-14);
  CHECK_REL(drw_length(p, k, eps), Le, 1e-14);
  CHECK(drw_time_scale(p, 0.0, eps) == 0.0 && drw_length(p, 0.0, eps) == 0.0);
  CHECK_REL(drw_lifetime(p, 3, 4, k, eps), 2.0 * TL, 1e-14);
  p.lifetime = EddyLifetime::RANDOM;
  double st = 0.0;
  for (int i = 0; i < M; i++) st += drw_lifetime(p, (uint64_t) i, 1, k, eps);
  CHECK_ABS(st / M, TL, 5.0 * TL / std::sqrt((double) M));    // exponential: sd = mean
  // crossing time
  const double tau = 1e-3, slip = 2.0 * Le / tau;
  CHECK_REL(drw_crossing_time(p, k, eps, tau, slip), -tau * std::log(1.0 - Le / (tau * slip)), 1e-14);
  CHECK(std::isinf(drw_crossing_time(p, k, eps, tau, 0.9 * Le / tau)));
  p.crossing = false;
  CHECK(std::isinf(drw_crossing_time(p, k, eps, tau, slip)));
}

}    // namespace

int main()
{
  test_sampling();
  test_vtk();
  test_dispersion();
  return vf_test::finish("test_field_dispersion");
}
