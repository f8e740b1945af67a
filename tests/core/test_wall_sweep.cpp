// Core unit tests of the swept bead and its walls (src_fix/core/wall_sweep.*), against closed
// forms for a 10 um bead:
//  - a plane (two triangles, z = 0): the bead falling obliquely touches at s = (h - R) / (V dt),
//    rebounds with v_n' = -e v_n (e from restitution()), sticks (J_t = -v_x m / 3.5: v_x' =
//    5/7 v_x) or slides (J_t = -f J_n), spins up by R J_t / I, ends at the touch point plus the
//    rest of the step with the new velocity (1e-12); one touch, the impulse J on the bead;
//  - an open edge (the y axis, triangle at x < 0): a bead moving along -x at height zc < R
//    touches at x = sqrt(R^2 - zc^2) with the normal from the edge to the centre and bounces
//    elastically (e = 1, no friction) about it;
//  - a vertex (apex of a triangle pointing along +x): the same with the centre at (x, yc, zc),
//    x = sqrt(R^2 - yc^2 - zc^2);
//  - the candidate cache changes nothing: 200 steps of a bead bouncing in a box of 12
//    triangles, with and without the cache, agree bit for bit, and the cache is used (lists
//    built) and the fast path (step_is_free) taken;
//  - the rod sweep: a sloped rod moving down onto an open edge touches when its axis line is R
//    from the edge (within the sweep's tolerance), at the foot of the perpendicular;
//  - the Hertz wall force at rest is k delta^1.5 along n, with no torque;
//  - moving walls: step_to_body then step_to_world returns the bead unchanged (1e-15) for a
//    rotating wall, and a translation subtracts and adds its velocity.
#include "check.h"
#include "impact.h"
#include "trimesh.h"
#include "vec3.h"
#include "wall_motion.h"
#include "wall_sweep.h"

#include <cmath>
#include <cstring>
#include <vector>

using namespace vf;

namespace {

const double RAD = 10e-6, RHO = 1540.0;
const double MASS = 4.0 / 3.0 * PI * RAD * RAD * RAD * RHO;

Triangle tri(const double a[3], const double b[3], const double c[3])
{
  Triangle t{};
  copy3(a, t.v[0]);
  copy3(b, t.v[1]);
  copy3(c, t.v[2]);
  double e1[3], e2[3];
  sub3(b, a, e1);
  sub3(c, a, e2);
  cross3(e1, e2, t.n);
  normalize3(t.n);
  t.wall = 0;
  return t;
}

// counts the touches and sums the impulses of a sweep
struct Tally : ImpactHooks {
  int touches = 0;
  double vn = 0.0, J[3] = {0, 0, 0};
  void touch(int, double v) override
  {
    touches++;
    vn = v;
  }
  void impulse(int, const double j[3], const double (*)[3]) override { axpy3(1.0, j, J); }
};

struct Bead {
  double x[3], v[3], w[3] = {0, 0, 0}, travel = 0.0;
  int count = -1, list[BeadCache::KMAX];
  double dist[BeadCache::KMAX], ref[3];
  BeadCache cache() { return {&count, list, dist, ref}; }
  SweepBead sweep_bead(double vy) { return {x, v, w, RAD, MASS, &travel, vy, nullptr}; }
};

// one step dt of a bead that ends at x (the integrator's drift): sweep from x - dt v
void step(WallSweep &ws, Bead &b, double dt, double vy, ImpactHooks &h, bool *free_step = nullptr)
{
  double d[3], p0[3];
  scale3(dt, b.v, d);
  sub3(b.x, d, p0);
  BeadCache c = b.cache();
  if (ws.step_is_free(c, p0, b.x, d, RAD)) {
    add3(p0, d, b.x);
    if (free_step) *free_step = true;
    return;
  }
  SweepBead sb = b.sweep_bead(vy);
  ws.sweep(sb, c, p0, 1.0, dt, nullptr, h);
}

// a bead falling at vz with vx along x onto the plane z = 0 (sticking or sliding friction)
void test_plane(double vx, double vz, bool sliding)
{
  const double L = 1e-3;
  const double a[3] = {-L, -L, 0}, b[3] = {L, -L, 0}, c[3] = {L, L, 0}, d[3] = {-L, L, 0};
  WallSweep ws;
  ws.set_mesh({tri(a, b, c), tri(a, c, d)});
  ws.build_index(RAD);
  ws.friction = 0.3;
  ws.skin = 2 * RAD;
  const double dt = 1e-6, h = RAD + 0.35 * vz * dt;
  const double vy = 1.0;    // yield velocity: plastic impact, e < 1
  Bead bd;
  const double p0[3] = {1e-5, 2e-5, h};
  bd.v[0] = vx; bd.v[1] = 0.0; bd.v[2] = -vz;
  for (int k = 0; k < 3; k++) bd.x[k] = p0[k] + dt * bd.v[k];
  Tally t;
  step(ws, bd, dt, vy, t);
  const double s = (h - RAD) / (vz * dt);
  const double e = restitution(vz, vy);
  CHECK(e < 1.0);
  const double Jn = (1.0 + e) * MASS * vz, I = 0.4 * MASS * RAD * RAD;
  // the slip vx needs the impulse vx m / 3.5 to stop (1/m + R^2/I = 3.5/m)
  CHECK((vx * MASS / 3.5 > 0.3 * Jn) == sliding);
  const double Jt = sliding ? -0.3 * Jn : -vx * MASS / 3.5;
  const double v1[3] = {vx + Jt / MASS, 0.0, e * vz};
  CHECK(t.touches == 1);
  CHECK_REL(t.vn, vz, 1e-12);
  for (int k = 0; k < 3; k++) CHECK_CLOSE(bd.v[k], v1[k], 1e-12, vz);
  CHECK_REL(bd.w[1], -RAD * Jt / I, 1e-12);
  CHECK_ABS(bd.w[0], 0.0, 1e-12 * vx / RAD);
  CHECK_ABS(bd.w[2], 0.0, 1e-12 * vx / RAD);
  CHECK_REL(t.J[2], Jn, 1e-12);
  CHECK_REL(t.J[0], Jt, 1e-11);
  const double xend[3] = {p0[0] + s * dt * vx + (1 - s) * dt * v1[0], p0[1],
                          RAD + (1 - s) * dt * v1[2]};
  for (int k = 0; k < 3; k++) CHECK_CLOSE(bd.x[k], xend[k], 1e-12, RAD);
}

// a bead moving along -x from x0 (y yc, z zc), elastic and frictionless, against one triangle
void bounce_on_feature(const Triangle &t, double yc, double zc)
{
  WallSweep ws;
  ws.set_mesh({t});
  ws.build_index(RAD);
  ws.friction = 0.0;
  ws.skin = 2 * RAD;
  const double V = 10.0, dt = 2e-6, x0 = 1.5 * RAD;
  Bead bd;
  bd.v[0] = -V; bd.v[1] = 0.0; bd.v[2] = 0.0;
  const double p0[3] = {x0, yc, zc};
  for (int k = 0; k < 3; k++) bd.x[k] = p0[k] + dt * bd.v[k];
  Tally tl;
  step(ws, bd, dt, 1e9, tl);    // a high yield velocity: e = 1
  const double xc = std::sqrt(RAD * RAD - yc * yc - zc * zc);
  const double s = (x0 - xc) / (V * dt);
  const double n[3] = {xc / RAD, yc / RAD, zc / RAD};
  const double v0[3] = {-V, 0.0, 0.0};
  double v1[3];
  copy3(v0, v1);
  axpy3(-2.0 * dot3(v0, n), n, v1);
  CHECK(tl.touches == 1);
  CHECK_REL(tl.vn, V * n[0], 1e-9);
  for (int k = 0; k < 3; k++) CHECK_CLOSE(bd.v[k], v1[k], 1e-9, V);
  const double xend[3] = {xc + (1 - s) * dt * v1[0], yc + (1 - s) * dt * v1[1],
                          zc + (1 - s) * dt * v1[2]};
  for (int k = 0; k < 3; k++) CHECK_CLOSE(bd.x[k], xend[k], 1e-9, RAD);
  for (int k = 0; k < 3; k++) CHECK_ABS(bd.w[k], 0.0, 1e-9);
}

void test_edge()
{
  const double L = 1e-3;
  const double a[3] = {0, -L, 0}, b[3] = {0, L, 0}, c[3] = {-L, 0, 0};
  bounce_on_feature(tri(a, c, b), 0.0, 4e-6);
}

void test_vertex()
{
  const double L = 1e-3;
  const double a[3] = {0, 0, 0}, b[3] = {-L, L, 0}, c[3] = {-L, -L, 0};
  bounce_on_feature(tri(a, b, c), 3e-6, 4e-6);
}

// a closed box of 12 triangles (normals inwards) with a bead bouncing inside
std::vector<Triangle> box(double H)
{
  std::vector<Triangle> out;
  const double P[8][3] = {{-H, -H, -H}, {H, -H, -H}, {H, H, -H}, {-H, H, -H},
                          {-H, -H, H},  {H, -H, H},  {H, H, H},  {-H, H, H}};
  const int F[6][4] = {{0, 1, 2, 3}, {4, 7, 6, 5}, {0, 4, 5, 1},
                       {1, 5, 6, 2}, {2, 6, 7, 3}, {3, 7, 4, 0}};
  for (auto &f : F) {
    out.push_back(tri(P[f[0]], P[f[1]], P[f[2]]));
    out.push_back(tri(P[f[0]], P[f[2]], P[f[3]]));
  }
  return out;
}

void test_cache_changes_nothing()
{
  double xs[2][3], vs[2][3], ws_[2][3];
  int builds = 0, frees = 0;
  for (int use = 0; use < 2; use++) {
    WallSweep ws;
    ws.set_mesh(box(1e-4));
    ws.build_index(RAD);
    ws.usecache = use == 1;
    ws.skin = 2 * RAD;
    Bead bd;
    bd.x[0] = 1e-5; bd.x[1] = -2e-5; bd.x[2] = 3e-5;
    bd.v[0] = 7.0; bd.v[1] = -3.0; bd.v[2] = 5.0;
    Tally t;
    for (int n = 0; n < 200; n++) {
      bool fr = false;
      axpy3(1e-6, bd.v, bd.x);    // the integrator's drift
      step(ws, bd, 1e-6, 2.0, t, &fr);
      if (use) {
        frees += fr;
        builds += bd.count >= 0;
      }
    }
    CHECK(t.touches > 5);
    copy3(bd.x, xs[use]);
    copy3(bd.v, vs[use]);
    copy3(bd.w, ws_[use]);
  }
  CHECK(std::memcmp(xs[0], xs[1], sizeof(xs[0])) == 0);
  CHECK(std::memcmp(vs[0], vs[1], sizeof(vs[0])) == 0);
  CHECK(std::memcmp(ws_[0], ws_[1], sizeof(ws_[0])) == 0);
  CHECK(builds > 0);
  CHECK(frees > 0);
}

void test_rod_edge()
{
  // one triangle at y < 0 in the plane z = 0: its edge on the x axis is open
  const double L = 1e-3;
  const double a[3] = {-L, 0, 0}, b[3] = {L, 0, 0}, c[3] = {0, -L, 0};
  WallSweep ws;
  ws.set_mesh({tri(a, c, b)});
  ws.build_index(RAD);
  const double l = 5e-5, zmid = 2e-5, k = -0.3, R = RAD, V = 10.0, dt = 2e-6;
  const double a0[3] = {0, -l, zmid - k * l}, b0[3] = {0, l, zmid + k * l};
  const double vel[3] = {0, 0, -V};
  double a1[3], b1[3];
  copy3(a0, a1);
  copy3(b0, b1);
  axpy3(dt, vel, a1);
  axpy3(dt, vel, b1);
  RodTouch touch;
  CHECK(ws.rod_first_touch(a0, a1, b0, b1, vel, vel, R, touch));
  // the axis line's distance from the x axis is z_mid / sqrt(1 + k^2)
  const double zt = R * std::sqrt(1.0 + k * k);
  const double s = (zmid - zt) / (V * dt);
  CHECK_ABS(touch.s, s, 2e-6 * R / (V * dt));
  const double yfoot = -k * zt / (1.0 + k * k);
  CHECK_ABS(touch.u, (yfoot + l) / (2 * l), 1e-5);
  const double nz = (zt + k * yfoot) / R;    // the axis point at the touch, R from the edge
  CHECK_ABS(touch.n[2], nz, 1e-5);
  // the touch's point is R from the edge: the nearest-edge search agrees
  double u, cpt[3];
  int kt;
  double as[3], bs[3];
  for (int j = 0; j < 3; j++) {
    as[j] = a0[j] + touch.s * (a1[j] - a0[j]);
    bs[j] = b0[j] + touch.s * (b1[j] - b0[j]);
  }
  const double dn = ws.rod_nearest_edge(as, bs, 1.01 * R, u, cpt, kt);
  CHECK(kt == 0);
  CHECK_CLOSE(dn, R, 2e-6, 0.0);
  CHECK_ABS(u, touch.u, 1e-9);
}

void test_hertz_at_rest()
{
  HertzDamping damping;
  const double estar = 1e10, delta = 1e-7, n[3] = {0, 0, 1}, v[3] = {0, 0, 0}, w[3] = {0, 0, 0};
  double F[3] = {0, 0, 0}, T[3] = {0, 0, 0};    // the law adds into them
  hertz_wall_force(damping, estar, 0.3, RAD, MASS, 0.4 * MASS * RAD * RAD, n, delta, v, w, 5.0,
                   1e9, 1e-9, F, T);
  const double k = hertz_stiffness(estar, RAD);
  CHECK_REL(F[2], k * std::pow(delta, 1.5), 1e-12);
  CHECK_ABS(F[0], 0.0, 0.0);
  for (int j = 0; j < 3; j++) CHECK_ABS(T[j], 0.0, 0.0);
}

void test_frames()
{
  const double o[3] = {1e-4, 0, 0}, ax[3] = {0, 0, 1};
  const WallMotion rot = WallMotion::rotate(o, ax, 1e-3);
  const double t0 = 3e-6, dt = 1e-7, t1 = t0 + dt;
  double R[3][3];
  rot.rotation(0.5 * (t0 + t1), R);
  double x[3] = {2e-5, -1e-5, 3e-5}, v[3] = {3.0, -1.0, 2.0}, w[3] = {100.0, 0.0, -50.0};
  const double x0[3] = {x[0], x[1], x[2]}, v0[3] = {v[0], v[1], v[2]}, w0[3] = {w[0], w[1], w[2]};
  double fs[FRAME_ROW];
  step_to_body(rot, R, t0, t1, dt, x, v, w, fs);
  step_to_world(rot, R, t1, x, v, w, fs);
  for (int k = 0; k < 3; k++) {
    CHECK_CLOSE(x[k], x0[k], 1e-12, 1e-4);
    CHECK_CLOSE(v[k], v0[k], 1e-12, 1.0);
    CHECK_CLOSE(w[k], w0[k], 1e-12, 1.0);
  }
  const double V[3] = {1.0, -2.0, 0.5};
  const WallMotion lin = WallMotion::linear(V);
  step_to_body(lin, R, t0, t1, dt, x, v, w, fs);
  for (int k = 0; k < 3; k++) CHECK_CLOSE(v[k], v0[k] - V[k], 1e-15, 1.0);
  for (int k = 0; k < 3; k++) CHECK_CLOSE(x[k], x0[k] - V[k] * t1, 1e-12, 1e-4);
  step_to_world(lin, R, t1, x, v, w, fs);
  for (int k = 0; k < 3; k++) CHECK_CLOSE(v[k], v0[k], 1e-15, 1.0);
}

}    // namespace

int main()
{
  test_plane(0.5, 20.0, false);
  test_plane(10.0, 2.0, true);
  test_edge();
  test_vertex();
  test_cache_changes_nothing();
  test_rod_edge();
  test_hertz_at_rest();
  test_frames();
  return vf_test::finish("test_wall_sweep");
}
