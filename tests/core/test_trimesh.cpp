// Core unit tests of the wall-mesh geometry queries (src_fix/core/trimesh.*, public functions
// only), against brute force on random triangles (lengths ~1e-4 m, a fiber bead's scale):
//  - closest_point: the point lies on the triangle (barycentric coordinates >= -1e-12) and no
//    sampled point of the triangle (a 60 x 60 barycentric grid plus its vertices) is nearer
//    (1e-12 of the size); the feature flag names a face only for interior points;
//  - sweep_sphere: at the returned fraction the sphere touches the triangle (distance R within
//    1e-9 R) and at 400 sampled earlier fractions it does not (distance > R - 1e-9 R); with no
//    hit, the sampled path keeps a distance >= R (1e-9 R); a plane-normal approach hits at
//    s = (h - R) / |d.n| (1e-12);
//  - segment_segment: no sampled pair of points (100 x 100) is nearer than the returned one
//    (1e-12), and the parameters reproduce the returned distance (1e-12);
//  - sweep_capsule_edge: the returned gap is in [0, tol] (minus 1e-9 R) and no sampled earlier
//    pose comes within R.
#include "check.h"
#include "trimesh.h"
#include "vec3.h"

#include <algorithm>
#include <cmath>

using namespace vf;
using vf_test::uniform;

namespace {

const double SIZE = 1e-4;

Triangle random_triangle()
{
  Triangle t{};
  double e1[3], e2[3];
  do {
    for (int k = 0; k < 3; k++)
      for (int d = 0; d < 3; d++) t.v[k][d] = uniform(-1.0, 1.0) * SIZE;
    sub3(t.v[1], t.v[0], e1);
    sub3(t.v[2], t.v[0], e2);
    cross3(e1, e2, t.n);
  } while (len3(t.n) < 0.05 * SIZE * SIZE);
  normalize3(t.n);
  t.wall = 0;
  return t;
}

void point_at(const Triangle &t, double u, double v, double p[3])
{
  for (int d = 0; d < 3; d++) p[d] = t.v[0][d] + u * (t.v[1][d] - t.v[0][d]) + v * (t.v[2][d] - t.v[0][d]);
}

double brute_distance(const Triangle &t, const double p[3])
{
  double best = HUGE_VAL;
  const int n = 60;
  for (int i = 0; i <= n; i++)
    for (int j = 0; i + j <= n; j++) {
      double q[3], r[3];
      point_at(t, (double) i / n, (double) j / n, q);
      sub3(p, q, r);
      best = std::min(best, len3(r));
    }
  return best;
}

double distance(const Triangle &t, const double p[3])
{
  double c[3];
  int f;
  return std::sqrt(closest_point(t, p, c, f));
}

void test_closest_point()
{
  int faces = 0, edges = 0, vertices = 0;
  for (int rep = 0; rep < 300; rep++) {
    const Triangle t = random_triangle();
    double p[3], c[3];
    for (int d = 0; d < 3; d++) p[d] = uniform(-1.5, 1.5) * SIZE;
    int feat;
    const double d2 = closest_point(t, p, c, feat);
    faces += feat == 0, edges += feat == 1, vertices += feat == 2;
    // c on the triangle: solve c - v0 = u e1 + v e2 (least squares, 2x2 normal equations)
    double e1[3], e2[3], r[3];
    sub3(t.v[1], t.v[0], e1);
    sub3(t.v[2], t.v[0], e2);
    sub3(c, t.v[0], r);
    const double a11 = dot3(e1, e1), a12 = dot3(e1, e2), a22 = dot3(e2, e2);
    const double b1 = dot3(e1, r), b2 = dot3(e2, r), det = a11 * a22 - a12 * a12;
    const double u = (a22 * b1 - a12 * b2) / det, v = (a11 * b2 - a12 * b1) / det;
    double back[3], off[3];
    point_at(t, u, v, back);
    sub3(back, c, off);
    CHECK_ABS(len3(off), 0.0, 1e-12 * SIZE);
    CHECK(u >= -1e-12 && v >= -1e-12 && u + v <= 1.0 + 1e-12);
    if (feat == 0) CHECK(u > 1e-12 && v > 1e-12 && u + v < 1.0 - 1e-12);
    double pc[3];
    sub3(p, c, pc);
    CHECK_REL(d2, dot3(pc, pc), 1e-12);
    // optimal: no sampled point nearer
    CHECK(std::sqrt(d2) <= brute_distance(t, p) + 1e-12 * SIZE);
  }
  CHECK(faces > 10 && edges > 10 && vertices > 10);    // all three regions were seen
}

void test_sweep_sphere()
{
  int hits = 0, misses = 0;
  for (int rep = 0; rep < 300; rep++) {
    const Triangle t = random_triangle();
    const double R = uniform(0.05, 0.3) * SIZE;
    // aimed near a point of the triangle, reaching 0.5 to 1.5 times as far
    double p0[3], d[3], aim[3];
    const double ua = uniform(0.0, 1.0), va = uniform(0.0, 1.0 - ua), reach = uniform(0.5, 1.5);
    point_at(t, ua, va, aim);
    for (int k = 0; k < 3; k++) {
      p0[k] = uniform(-2.0, 2.0) * SIZE;
      d[k] = reach * (aim[k] + uniform(-0.3, 0.3) * SIZE - p0[k]);
    }
    if (distance(t, p0) <= R) continue;
    double s;
    const bool hit = sweep_sphere(t, p0, d, R, s);
    double q[3];
    const int ns = 400;
    const double upto = hit ? s : 1.0;
    double closest = HUGE_VAL;
    for (int k = 0; k < ns; k++) {
      copy3(p0, q);
      axpy3(upto * k / ns, d, q);
      closest = std::min(closest, distance(t, q));
    }
    CHECK(closest >= R * (1.0 - 1e-9));
    if (hit) {
      hits++;
      CHECK(s >= 0.0 && s <= 1.0);
      copy3(p0, q);
      axpy3(s, d, q);
      CHECK_REL(distance(t, q), R, 1e-9);
    } else {
      misses++;
      copy3(p0, q);
      axpy3(1.0, d, q);
      CHECK(distance(t, q) >= R * (1.0 - 1e-9));
    }
  }
  std::printf("sweep_sphere: %d hits, %d misses\n", hits, misses);
  CHECK(hits > 20 && misses > 20);
  // head-on onto the face's centre from height h: s = (h - R) / |d.n|
  const Triangle t = random_triangle();
  double cen[3] = {0, 0, 0}, p0[3], d[3];
  for (int k = 0; k < 3; k++) axpy3(1.0 / 3.0, t.v[k], cen);
  const double h = 0.5 * SIZE, R = 0.1 * SIZE;
  copy3(cen, p0);
  axpy3(h, t.n, p0);
  scale3(-2.0 * h, t.n, d);
  double s;
  CHECK(sweep_sphere(t, p0, d, R, s));
  CHECK_REL(s, (h - R) / (2.0 * h), 1e-12);
  // receding from an overlap: no hit; approaching: s = 0
  copy3(cen, p0);
  axpy3(0.5 * R, t.n, p0);
  scale3(SIZE, t.n, d);
  CHECK(!sweep_sphere(t, p0, d, R, s));
  scale3(-SIZE, t.n, d);
  CHECK(sweep_sphere(t, p0, d, R, s) && s == 0.0);
}

void at(const double a[3], const double b[3], double u, double out[3])
{
  for (int d = 0; d < 3; d++) out[d] = a[d] + u * (b[d] - a[d]);
}

void test_segments()
{
  for (int rep = 0; rep < 300; rep++) {
    double a[3], b[3], p[3], q[3];
    for (int d = 0; d < 3; d++) {
      a[d] = uniform(-1, 1) * SIZE, b[d] = uniform(-1, 1) * SIZE;
      p[d] = uniform(-1, 1) * SIZE, q[d] = uniform(-1, 1) * SIZE;
    }
    if (rep % 10 == 0) for (int d = 0; d < 3; d++) q[d] = p[d] + 0.7 * (b[d] - a[d]);    // parallel
    double u, w;
    const double d2 = segment_segment(a, b, p, q, u, w);
    CHECK(u >= 0.0 && u <= 1.0 && w >= 0.0 && w <= 1.0);
    double x[3], y[3], r[3];
    at(a, b, u, x);
    at(p, q, w, y);
    sub3(x, y, r);
    CHECK_ABS(std::sqrt(dot3(r, r)), std::sqrt(d2), 1e-12 * SIZE);
    double best = HUGE_VAL;
    for (int i = 0; i <= 100; i++)
      for (int j = 0; j <= 100; j++) {
        at(a, b, i / 100.0, x);
        at(p, q, j / 100.0, y);
        sub3(x, y, r);
        best = std::min(best, len3(r));
      }
    CHECK(std::sqrt(d2) <= best + 1e-12 * SIZE);
  }
}

void test_capsule_edge()
{
  int hits = 0;
  for (int rep = 0; rep < 200; rep++) {
    double a0[3], b0[3], da[3], db[3], p[3], q[3];
    for (int d = 0; d < 3; d++) {
      a0[d] = uniform(-1, 1) * SIZE, b0[d] = uniform(-1, 1) * SIZE;
      da[d] = uniform(-2, 2) * SIZE, db[d] = uniform(-2, 2) * SIZE;
      p[d] = uniform(-1, 1) * SIZE, q[d] = uniform(-1, 1) * SIZE;
    }
    const double R = 0.05 * SIZE, tol = 1e-3 * R;
    double u, w;
    if (segment_segment(a0, b0, p, q, u, w) <= (R + tol) * (R + tol)) continue;
    double s;
    const bool hit = sweep_capsule_edge(a0, b0, da, db, p, q, R, tol, s, u, w);
    auto gap = [&](double f) {
      double a[3], b[3], uu, ww;
      copy3(a0, a), axpy3(f, da, a);
      copy3(b0, b), axpy3(f, db, b);
      return std::sqrt(segment_segment(a, b, p, q, uu, ww)) - R;
    };
    const double upto = hit ? s : 1.0;
    double g = HUGE_VAL;
    for (int k = 0; k < 400; k++) g = std::min(g, gap(upto * k / 400.0));
    CHECK(g >= -1e-9 * R);
    if (hit) {
      hits++;
      CHECK(gap(s) >= -1e-9 * R && gap(s) <= tol + 1e-9 * R);
    } else {
      CHECK(gap(1.0) >= -1e-9 * R);
    }
  }
  std::printf("sweep_capsule_edge: %d hits\n", hits);
  CHECK(hits > 10);
}

}    // namespace

// the wall command's file arguments: names ending in .stl, any case
void test_stl_names()
{
  CHECK(is_stl_name("housing.stl") && is_stl_name("meshes/B/SPINDLE.STL") && is_stl_name(".Stl"));
  CHECK(!is_stl_name("stl") && !is_stl_name("units") && !is_stl_name("wall.stl.gz"));
}

int main()
{
  test_stl_names();
  test_closest_point();
  test_sweep_sphere();
  test_segments();
  test_capsule_edge();
  return vf_test::finish("test_trimesh");
}
