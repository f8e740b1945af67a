// Triangle-mesh walls: STL reader, checks, grid index, closest feature, swept sphere.
#include "trimesh.h"
#include "vec3.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

namespace vf {

namespace {

std::string fmt_point(const double p[3])
{
  std::ostringstream s;
  s.precision(9);
  s << "(" << p[0] << ", " << p[1] << ", " << p[2] << ")";
  return s.str();
}

void finish_triangle(Triangle &t)
{
  double e1[3], e2[3];
  sub3(t.v[1], t.v[0], e1);
  sub3(t.v[2], t.v[0], e2);
  cross3(e1, e2, t.n);
  normalize3(t.n);
}

std::vector<Triangle> read_binary(const std::string &path, const std::string &data, double scale,
                                  int wall)
{
  uint32_t n = 0;
  std::memcpy(&n, data.data() + 80, 4);
  const size_t need = 84 + 50 * (size_t) n;
  if (data.size() < need)
    throw std::runtime_error("STL file " + path + " is truncated: its header announces " +
                             std::to_string(n) + " triangles (" + std::to_string(need) +
                             " bytes) but it has " + std::to_string(data.size()) + " bytes");
  std::vector<Triangle> out(n);
  for (uint32_t k = 0; k < n; k++) {
    const char *rec = data.data() + 84 + 50 * (size_t) k;
    float f[12];
    std::memcpy(f, rec, 48);
    for (int a = 0; a < 3; a++)
      for (int c = 0; c < 3; c++) out[k].v[a][c] = scale * (double) f[3 + 3 * a + c];
    out[k].wall = wall;
    finish_triangle(out[k]);
  }
  return out;
}

std::vector<Triangle> read_ascii(const std::string &path, const std::string &data, double scale,
                                 int wall)
{
  std::istringstream in(data);
  std::string line;
  std::vector<Triangle> out;
  int lineno = 0, nv = 0, infacet = 0;
  Triangle t{};
  while (std::getline(in, line)) {
    lineno++;
    std::istringstream ls(line);
    std::string word;
    if (!(ls >> word)) continue;
    for (auto &ch : word) ch = (char) std::tolower((unsigned char) ch);
    if (word == "facet") {
      if (infacet)
        throw std::runtime_error("STL file " + path + " line " + std::to_string(lineno) +
                                 ": 'facet' before 'endfacet' of the previous facet");
      infacet = 1;
      nv = 0;
    } else if (word == "vertex") {
      double x[3];
      if (!infacet || !(ls >> x[0] >> x[1] >> x[2]))
        throw std::runtime_error("STL file " + path + " line " + std::to_string(lineno) +
                                 ": malformed vertex line '" + line + "'");
      if (nv >= 3)
        throw std::runtime_error("STL file " + path + " line " + std::to_string(lineno) +
                                 ": facet with more than 3 vertices");
      for (int c = 0; c < 3; c++) t.v[nv][c] = scale * x[c];
      nv++;
    } else if (word == "endfacet") {
      if (!infacet || nv != 3)
        throw std::runtime_error("STL file " + path + " line " + std::to_string(lineno) +
                                 ": facet with " + std::to_string(nv) + " vertices (need 3)");
      t.wall = wall;
      finish_triangle(t);
      out.push_back(t);
      infacet = 0;
    } else if (word == "solid" || word == "endsolid" || word == "outer" || word == "endloop") {
      continue;
    } else {
      throw std::runtime_error("STL file " + path + " line " + std::to_string(lineno) +
                               ": unexpected '" + word + "'");
    }
  }
  if (infacet)
    throw std::runtime_error("STL file " + path + " is truncated: it ends inside a facet (line " +
                             std::to_string(lineno) + ")");
  return out;
}

}    // namespace

bool is_stl_name(const std::string &s)
{
  if (s.size() < 4) return false;
  std::string e = s.substr(s.size() - 4);
  for (auto &c : e) c = (char) std::tolower((unsigned char) c);
  return e == ".stl";
}

std::vector<Triangle> read_stl(const std::string &path, double scale, int wall)
{
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error("Cannot open STL file " + path);
  std::string data((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  if (data.empty()) throw std::runtime_error("STL file " + path + " is empty");
  // binary if the size matches the triangle count of the header; else ASCII if it says "solid"
  bool binary = false;
  if (data.size() >= 84) {
    uint32_t n = 0;
    std::memcpy(&n, data.data() + 80, 4);
    if (data.size() == 84 + 50 * (size_t) n) binary = true;
  }
  size_t p = data.find_first_not_of(" \t\r\n");
  const bool solid = !binary && p != std::string::npos && data.compare(p, 5, "solid") == 0;
  const bool ascii = solid && data.find("facet", p) != std::string::npos;
  // text only (no byte below 9, no DEL): not a binary STL whose header starts with "solid"
  const bool text = std::none_of(data.begin(), data.end(), [](char c) {
    const unsigned char u = (unsigned char) c;
    return u < 9 || u == 127;
  });
  std::vector<Triangle> tri;
  if (binary) tri = read_binary(path, data, scale, wall);
  else if (ascii) tri = read_ascii(path, data, scale, wall);
  else if (solid && (text || data.size() < 84))
    throw std::runtime_error("ASCII STL file " + path + " has no facets: a 'solid' with no triangles");
  else if (data.size() < 84)
    throw std::runtime_error("STL file " + path + " is truncated: " + std::to_string(data.size()) +
                             " bytes, shorter than a binary STL header (84 bytes)");
  else tri = read_binary(path, data, scale, wall);    // reports the truncation
  if (tri.empty()) throw std::runtime_error("STL file " + path + " has no triangles");
  return tri;
}

int check_mesh(const std::vector<Triangle> &tri, const std::string &name)
{
  std::map<std::array<double, 3>, int> vid;
  std::vector<std::array<int, 3>> tv(tri.size());
  for (size_t k = 0; k < tri.size(); k++) {
    const Triangle &t = tri[k];
    double e[3][3], lmax = 0.0;
    for (int a = 0; a < 3; a++) {
      for (int c = 0; c < 3; c++)
        if (!std::isfinite(t.v[a][c]))
          throw std::runtime_error("STL file " + name + " triangle " + std::to_string(k) +
                                   " has a non-finite coordinate");
      sub3(t.v[(a + 1) % 3], t.v[a], e[a]);
      lmax = std::max(lmax, len3(e[a]));
    }
    double cr[3];
    cross3(e[0], e[1], cr);
    if (!(len3(cr) > 1e-10 * lmax * lmax) || lmax == 0.0)
      throw std::runtime_error("STL file " + name + " triangle " + std::to_string(k) +
                               " is degenerate (zero area or sliver) at " + fmt_point(t.v[0]));
    for (int a = 0; a < 3; a++) {
      std::array<double, 3> key = {t.v[a][0], t.v[a][1], t.v[a][2]};
      auto it = vid.emplace(key, (int) vid.size()).first;
      tv[k][a] = it->second;
    }
    if (tv[k][0] == tv[k][1] || tv[k][1] == tv[k][2] || tv[k][0] == tv[k][2])
      throw std::runtime_error("STL file " + name + " triangle " + std::to_string(k) +
                               " is degenerate (repeated vertex) at " + fmt_point(t.v[0]));
  }
  // edge (lo, hi) -> count and the direction of the first use
  std::map<std::pair<int, int>, std::array<int, 3>> edges;    // count, dir, first triangle
  for (size_t k = 0; k < tri.size(); k++) {
    for (int a = 0; a < 3; a++) {
      const int i = tv[k][a], j = tv[k][(a + 1) % 3];
      const std::pair<int, int> key(std::min(i, j), std::max(i, j));
      const int dir = i < j ? 1 : -1;
      auto it = edges.find(key);
      if (it == edges.end()) {
        edges[key] = {1, dir, (int) k};
        continue;
      }
      auto &rec = it->second;
      rec[0]++;
      if (rec[0] > 2)
        throw std::runtime_error("STL file " + name + " is non-manifold: the edge from " +
                                 fmt_point(tri[k].v[a]) + " to " +
                                 fmt_point(tri[k].v[(a + 1) % 3]) +
                                 " is shared by more than two triangles (triangle " +
                                 std::to_string(k) + ")");
      if (rec[1] == dir)
        throw std::runtime_error("STL file " + name + " is not consistently oriented: triangles " +
                                 std::to_string(rec[2]) + " and " + std::to_string(k) +
                                 " run their shared edge in the same direction");
    }
  }
  int nboundary = 0;
  for (const auto &e : edges)
    if (e.second[0] == 1) nboundary++;
  return nboundary;
}

void bounding_box(const std::vector<Triangle> &tri, double lo[3], double hi[3])
{
  for (int c = 0; c < 3; c++) {
    lo[c] = 1e300;
    hi[c] = -1e300;
  }
  for (const auto &t : tri)
    for (int a = 0; a < 3; a++)
      for (int c = 0; c < 3; c++) {
        lo[c] = std::min(lo[c], t.v[a][c]);
        hi[c] = std::max(hi[c], t.v[a][c]);
      }
}

double closest_point(const Triangle &t, const double p[3], double c[3], int &feature)
{
  // barycentric region test (Voronoi regions of vertices, edges, face)
  const double *a = t.v[0], *b = t.v[1], *cc = t.v[2];
  double ab[3], ac[3], ap[3];
  sub3(b, a, ab);
  sub3(cc, a, ac);
  sub3(p, a, ap);
  auto finish = [&](int feat) {
    feature = feat;
    double dpc[3];
    sub3(p, c, dpc);
    return dot3(dpc, dpc);
  };
  const double d1 = dot3(ab, ap), d2 = dot3(ac, ap);
  if (d1 <= 0.0 && d2 <= 0.0) { copy3(a, c); return finish(2); }
  double bp[3];
  sub3(p, b, bp);
  const double d3 = dot3(ab, bp), d4 = dot3(ac, bp);
  if (d3 >= 0.0 && d4 <= d3) { copy3(b, c); return finish(2); }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double w = d1 / (d1 - d3);
    copy3(a, c); axpy3(w, ab, c);
    return finish(1);
  }
  double cp[3];
  sub3(p, cc, cp);
  const double d5 = dot3(ab, cp), d6 = dot3(ac, cp);
  if (d6 >= 0.0 && d5 <= d6) { copy3(cc, c); return finish(2); }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double w = d2 / (d2 - d6);
    copy3(a, c); axpy3(w, ac, c);
    return finish(1);
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    double bc[3];
    sub3(cc, b, bc);
    copy3(b, c); axpy3(w, bc, c);
    return finish(1);
  }
  const double den = 1.0 / (va + vb + vc);
  const double v = vb * den, w = vc * den;
  copy3(a, c); axpy3(v, ab, c); axpy3(w, ac, c);
  return finish(0);
}

namespace {
// smallest s in [0,1] with |q + s d|^2 = R^2 given |q|^2 > R^2 (a point entering a sphere)
bool enter_sphere(const double q[3], const double d[3], double R, double &s)
{
  const double A = dot3(d, d), B = dot3(q, d), C = dot3(q, q) - R * R;
  if (A <= 0.0 || B >= 0.0) return false;
  const double disc = B * B - A * C;
  if (disc < 0.0) return false;
  s = C / (-B + std::sqrt(disc));    // = (-B - sqrt(disc)) / A, stable form
  return s >= 0.0 && s <= 1.0;
}
}    // namespace

bool sweep_sphere(const Triangle &t, const double p0[3], const double d[3], double R, double &s)
{
  double c[3];
  int feat;
  const double dist2 = closest_point(t, p0, c, feat);
  if (dist2 <= R * R) {
    double gap[3];
    sub3(p0, c, gap);
    if (dot3(gap, d) < 0.0) { s = 0.0; return true; }
    return false;
  }
  // every point of the path is within |d| of p0: farther than R + |d| from t, no touch
  const double reach = (R + len3(d)) * (1.0 + 1e-9);
  if (dist2 > reach * reach) return false;
  double best = 2.0;
  // face: the plane offset by R on the side the sphere comes from
  {
    double ap[3];
    sub3(p0, t.v[0], ap);
    const double h0 = dot3(ap, t.n), hd = dot3(d, t.n);
    const double side = h0 >= 0.0 ? 1.0 : -1.0;
    if (side * hd < 0.0 && std::fabs(h0) > R) {
      const double sf = (std::fabs(h0) - R) / (-side * hd);
      if (sf <= 1.0) {
        double q[3];
        copy3(p0, q); axpy3(sf, d, q);
        axpy3(-side * R, t.n, q);    // foot point on the plane
        double cq[3];
        int f2;
        const double dd = closest_point(t, q, cq, f2);
        if (f2 == 0 || dd <= 1e-24 * R * R) best = std::min(best, sf);
      }
    }
  }
  // edges: a point entering the infinite cylinder around the edge line, foot within the edge
  for (int a = 0; a < 3; a++) {
    const double *va = t.v[a], *vb = t.v[(a + 1) % 3];
    double e[3], q[3];
    sub3(vb, va, e);
    sub3(p0, va, q);
    const double ee = dot3(e, e);
    // components perpendicular to e
    double qp[3], dp[3];
    copy3(q, qp); axpy3(-dot3(q, e) / ee, e, qp);
    copy3(d, dp); axpy3(-dot3(d, e) / ee, e, dp);
    double se;
    if (dot3(qp, qp) > R * R && enter_sphere(qp, dp, R, se)) {
      double qs[3];
      copy3(q, qs); axpy3(se, d, qs);
      const double u = dot3(qs, e) / ee;
      if (u >= 0.0 && u <= 1.0) best = std::min(best, se);
    }
  }
  // vertices
  for (int a = 0; a < 3; a++) {
    double q[3], sv;
    sub3(p0, t.v[a], q);
    if (enter_sphere(q, d, R, sv)) best = std::min(best, sv);
  }
  if (best > 1.0) return false;
  s = best;
  return true;
}

double segment_segment(const double a[3], const double b[3], const double p[3], const double q[3],
                       double &u, double &w)
{
  double d1[3], d2[3], r[3];
  sub3(b, a, d1);
  sub3(q, p, d2);
  sub3(a, p, r);
  const double A = dot3(d1, d1), E = dot3(d2, d2), B = dot3(d1, d2);
  const double C = dot3(d1, r), F = dot3(d2, r);
  auto clamp01 = [](double t) { return std::min(1.0, std::max(0.0, t)); };
  const double den = A * E - B * B;
  if (den > 1e-12 * A * E) {
    u = clamp01((B * F - C * E) / den);
  } else {
    // parallel: the middle of the part of a-b that the edge's projection covers
    const double up = -C / A, uq = (B - C) / A;
    const double lo = std::max(0.0, std::min(up, uq)), hi = std::min(1.0, std::max(up, uq));
    u = lo <= hi ? 0.5 * (lo + hi) : clamp01(0.5 * (up + uq));
  }
  w = (B * u + F) / E;
  if (w < 0.0) {
    w = 0.0;
    u = clamp01(-C / A);
  } else if (w > 1.0) {
    w = 1.0;
    u = clamp01((B - C) / A);
  }
  double g[3];
  for (int k = 0; k < 3; k++) g[k] = r[k] + u * d1[k] - w * d2[k];
  return dot3(g, g);
}

double point_segment(const double c[3], const double p[3], const double q[3])
{
  double e[3], g[3];
  sub3(q, p, e);
  sub3(c, p, g);
  const double ee = dot3(e, e);
  const double t = ee > 0.0 ? std::min(1.0, std::max(0.0, dot3(g, e) / ee)) : 0.0;
  axpy3(-t, e, g);
  return dot3(g, g);
}

namespace {
// distance of the segment a-b to the line through p with direction e (ee = |e|^2): the distance
// of the origin to the segment's projection on the plane normal to e
double segment_line(const double a[3], const double b[3], const double p[3], const double e[3],
                    double ee)
{
  double pa[3], pb[3], d[3];
  sub3(a, p, pa);
  sub3(b, p, pb);
  axpy3(-dot3(pa, e) / ee, e, pa);
  axpy3(-dot3(pb, e) / ee, e, pb);
  sub3(pb, pa, d);
  const double dd = dot3(d, d);
  const double t = dd > 0.0 ? std::min(1.0, std::max(0.0, -dot3(pa, d) / dd)) : 0.0;
  axpy3(t, d, pa);
  return len3(pa);
}
}    // namespace

bool sweep_capsule_edge(const double a0[3], const double b0[3], const double da[3],
                        const double db[3], const double p[3], const double q[3], double R,
                        double tol, double &s, double &u, double &w, int maxit)
{
  const double vmax = std::max(len3(da), len3(db));
  s = 0.0;
  // motion across the edge's line: the components of da, db normal to the edge
  double e[3];
  sub3(q, p, e);
  const double ee = dot3(e, e);
  double dap[3], dbp[3];
  copy3(da, dap); axpy3(-dot3(da, e) / ee, e, dap);
  copy3(db, dbp); axpy3(-dot3(db, e) / ee, e, dbp);
  const double vperp = std::max(len3(dap), len3(dbp));
  for (int it = 0; it < maxit; it++) {
    double a[3], b[3];
    copy3(a0, a); axpy3(s, da, a);
    copy3(b0, b); axpy3(s, db, b);
    const double gap = std::sqrt(segment_segment(a, b, p, q, u, w)) - R;
    if (gap <= tol) return true;
    // the axis's distance to the edge's line (no more than to the edge) changes only with the
    // motion across the line
    const double gl = segment_line(a, b, p, e, ee) - R;
    if (!(vperp > 0.0) && gl > tol) return false;    // never nearer the line
    double ds = gap / vmax;
    if (vperp > 0.0) ds = std::max(ds, gl / vperp);
    s += ds;
    if (s > 1.0) return false;
  }
  return true;    // grazing: a touch at the current s
}

std::vector<char> rod_edges(const std::vector<Triangle> &tri)
{
  std::map<std::array<double, 3>, int> vid;
  auto id = [&](const double *v) {
    return vid.emplace(std::array<double, 3>{v[0], v[1], v[2]}, (int) vid.size()).first->second;
  };
  std::map<std::pair<int, int>, std::vector<std::pair<int, int>>> uses;    // edge -> (tri, e)
  for (size_t k = 0; k < tri.size(); k++)
    for (int e = 0; e < 3; e++) {
      const int i = id(tri[k].v[e]), j = id(tri[k].v[(e + 1) % 3]);
      uses[{std::min(i, j), std::max(i, j)}].push_back({(int) k, e});
    }
  std::vector<char> flag(3 * tri.size(), 0);
  for (const auto &kv : uses) {
    const auto &u = kv.second;
    if (u.size() == 1) {
      flag[3 * u[0].first + u[0].second] = 1;    // open edge
    } else if (u.size() == 2) {
      const Triangle &t1 = tri[u[0].first], &t2 = tri[u[1].first];
      const double *p = t1.v[u[0].second];
      const double *o2 = t2.v[(u[1].second + 2) % 3];    // t2's vertex off the edge
      double d[3], ed[3];
      sub3(o2, p, d);
      sub3(t1.v[(u[0].second + 1) % 3], p, ed);
      if (dot3(d, t1.n) < -1e-9 * len3(ed)) flag[3 * u[0].first + u[0].second] = 1;    // convex
    } else {
      for (const auto &te : u) flag[3 * te.first + te.second] = 1;
    }
  }
  return flag;
}

void MeshIndex::build(const std::vector<Triangle> &tri, double margin, int max_bins)
{
  double lo[3], hi[3], asum = 0.0;
  bounding_box(tri, lo, hi);
  for (const auto &t : tri) {
    double e1[3], e2[3], cr[3];
    sub3(t.v[1], t.v[0], e1);
    sub3(t.v[2], t.v[0], e2);
    cross3(e1, e2, cr);
    asum += 0.5 * len3(cr);
  }
  // bin edge: the size of a typical triangle (square root of the mean area: long slivers of a
  // revolved surface are listed in several bins), no smaller than the margin, capped in count
  const double tsize = tri.empty() ? 1.0 : std::sqrt(asum / tri.size());
  h = std::max(tsize, margin);
  for (int c = 0; c < 3; c++) {
    lo[c] -= margin;
    hi[c] += margin;
  }
  double vol = 1.0;
  for (int c = 0; c < 3; c++) vol *= std::max(hi[c] - lo[c], h);
  if (vol / (h * h * h) > max_bins) h = std::cbrt(vol / max_bins);
  for (int c = 0; c < 3; c++) {
    lo_[c] = lo[c];
    nb[c] = std::max(1, (int) std::ceil((hi[c] - lo[c]) / h));
  }
  const long n = nbins();
  std::vector<int> count(n + 1, 0);
  auto range = [&](const Triangle &t, int ilo[3], int ihi[3]) {
    for (int c = 0; c < 3; c++) {
      double a = std::min({t.v[0][c], t.v[1][c], t.v[2][c]}) - margin;
      double b = std::max({t.v[0][c], t.v[1][c], t.v[2][c]}) + margin;
      ilo[c] = std::clamp((int) std::floor((a - lo_[c]) / h), 0, nb[c] - 1);
      ihi[c] = std::clamp((int) std::floor((b - lo_[c]) / h), 0, nb[c] - 1);
    }
  };
  for (int pass = 0; pass < 2; pass++) {
    if (pass == 1) {
      start.assign(n + 1, 0);
      for (long b = 0; b < n; b++) start[b + 1] = start[b] + count[b];
      items.assign(start[n], 0);
      std::fill(count.begin(), count.end(), 0);
    }
    for (size_t k = 0; k < tri.size(); k++) {
      int ilo[3], ihi[3];
      range(tri[k], ilo, ihi);
      for (int i = ilo[0]; i <= ihi[0]; i++)
        for (int j = ilo[1]; j <= ihi[1]; j++)
          for (int l = ilo[2]; l <= ihi[2]; l++) {
            const long b = ((long) l * nb[1] + j) * nb[0] + i;
            if (pass == 1) items[start[b] + count[b]] = (int) k;
            count[b]++;
          }
    }
  }
  stamp.assign(tri.size(), 0);
  cur = 0;
}

void MeshIndex::query(const double lo[3], const double hi[3], std::vector<int> &out) const
{
  out.clear();
  int ilo[3], ihi[3];
  for (int c = 0; c < 3; c++) {
    const double a = (lo[c] - lo_[c]) / h, b = (hi[c] - lo_[c]) / h;
    if (b < 0.0 || a >= nb[c]) return;    // outside the mesh's box
    ilo[c] = std::max(0, (int) std::floor(a));
    ihi[c] = std::min(nb[c] - 1, (int) std::floor(b));
  }
  if (++cur == 0) {
    std::fill(stamp.begin(), stamp.end(), 0);
    cur = 1;
  }
  for (int l = ilo[2]; l <= ihi[2]; l++)
    for (int j = ilo[1]; j <= ihi[1]; j++)
      for (int i = ilo[0]; i <= ihi[0]; i++) {
        const long b = ((long) l * nb[1] + j) * nb[0] + i;
        for (int m = start[b]; m < start[b + 1]; m++) {
          const int k = items[m];
          if (stamp[k] != cur) {
            stamp[k] = cur;
            out.push_back(k);
          }
        }
      }
}

}    // namespace vf
