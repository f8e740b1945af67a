#include "wall_sweep.h"

#include "vec3.h"

#include <algorithm>
#include <cmath>

namespace vf {

void WallSweep::set_mesh(std::vector<Triangle> tri)
{
  tri_ = std::move(tri);
  rodedge_ = rod_edges(tri_);
  rodbox_.assign(6 * tri_.size(), 0.0);
  for (size_t t = 0; t < tri_.size(); t++) {
    if (!rodedge_[3 * t] && !rodedge_[3 * t + 1] && !rodedge_[3 * t + 2]) {
      rodbox_[6 * t] = 1.0;    // empty box: lo > hi
      rodbox_[6 * t + 3] = -1.0;
      continue;
    }
    for (int c = 0; c < 3; c++) {
      rodbox_[6 * t + c] = std::min({tri_[t].v[0][c], tri_[t].v[1][c], tri_[t].v[2][c]});
      rodbox_[6 * t + 3 + c] = std::max({tri_[t].v[0][c], tri_[t].v[1][c], tri_[t].v[2][c]});
    }
  }
  double lo[3], hi[3], ext[3];
  bounding_box(tri_, lo, hi);
  sub3(hi, lo, ext);
  diag_ = len3(ext);
}

void WallSweep::build_index(double rmax)
{
  index_.build(tri_, 2.0 * rmax);
}

bool WallSweep::outside_box(int t, const double lo[3], const double hi[3]) const
{
  const double *bx = &rodbox_[6 * t];
  return bx[0] > hi[0] || bx[3] < lo[0] || bx[1] > hi[1] || bx[4] < lo[1] || bx[2] > hi[2] ||
      bx[5] < lo[2];
}

double WallSweep::nearest(const double p[3], double range, int &k, double c[3], int &feature)
{
  const double lo[3] = {p[0] - range, p[1] - range, p[2] - range};
  const double hi[3] = {p[0] + range, p[1] + range, p[2] + range};
  index_.query(lo, hi, cand_);
  double best = -1.0;
  k = -1;
  for (int t : cand_) {
    double q[3];
    int f;
    const double d2 = closest_point(tri_[t], p, q, f);
    if (d2 <= range * range && (best < 0.0 || d2 < best)) {
      best = d2;
      k = t;
      feature = f;
      copy3(q, c);
    }
  }
  return best < 0.0 ? -1.0 : std::sqrt(best);
}

bool WallSweep::bead_contact(const double p[3], double R, double n[3], double &delta, int &k)
{
  int feat;
  double c[3];
  const double dist = nearest(p, R, k, c, feat);
  if (dist < 0.0 || dist >= R) return false;
  sub3(p, c, n);
  if (normalize3(n) <= 0.0) copy3(tri_[k].n, n);
  delta = R - dist;
  return true;
}

int WallSweep::start_state(const double p[3], double R, double rmax, double &d, int &k)
{
  // the search for the nearest triangle widens up to the mesh's extent
  int feat;
  double c[3];
  d = -1.0;
  k = -1;
  for (double range = std::max(2.0 * rmax, index_.bin_size()); d < 0.0 && range < 4.0 * diag_;
       range *= 2.0)
    d = nearest(p, range, k, c, feat);
  if (d < 0.0) return 0;
  if (d < R * (1.0 - 1e-9)) return 1;
  // side: face normal, or the mean normal of all equally near triangles at an edge/vertex
  double nsum[3] = {0, 0, 0};
  for (int t : cand_) {
    double q[3];
    int f;
    const double d2 = closest_point(tri_[t], p, q, f);
    if (std::sqrt(d2) <= d * (1.0 + 1e-9) + 1e-15) axpy3(1.0, tri_[t].n, nsum);
  }
  double g[3];
  sub3(p, c, g);
  return dot3(g, nsum) < 0.0 ? 2 : 0;
}

bool WallSweep::rod_starts_across(const double a[3], const double b[3], double R, double &d,
                                  int &k)
{
  double lo[3], hi[3];
  for (int c = 0; c < 3; c++) {
    lo[c] = std::min(a[c], b[c]) - R;
    hi[c] = std::max(a[c], b[c]) + R;
  }
  index_.query(lo, hi, cand_);
  for (int t : cand_)
    for (int e = 0; e < 3; e++) {
      if (!rodedge_[3 * t + e]) continue;
      double u, w;
      const double dd =
          std::sqrt(segment_segment(a, b, tri_[t].v[e], tri_[t].v[(e + 1) % 3], u, w));
      if (dd < 0.99 * R && u > 1e-6 && u < 1.0 - 1e-6) {
        d = dd;
        k = t;
        return true;
      }
    }
  return false;
}

/* ----------------------------------------------------------------------
   A superset of the triangles the sphere can touch. The bead's list holds the triangles within
   radius + skin of its reference position x_r, with their distances d_t from it; every point of
   the path lies within r = max(|p0 - x_r|, |p0 + d - x_r|) of x_r, so a triangle with
   d_t > R + r cannot be touched. The list is rebuilt at p0 when r passes the skin (as a
   neighbour list); a step longer than the skin, or a bead with more than KMAX triangles in
   reach, uses the grid index directly.
------------------------------------------------------------------------- */

void WallSweep::candidates(BeadCache &bc, const double p0[3], const double d[3], double R,
                           double radius)
{
  int &count = *bc.count;
  double p1[3];
  add3(p0, d, p1);
  const double dlen = len3(d);
  auto from_list = [&](double r) {
    const double reach = (R + r) * (1.0 + 1e-9);
    cand_.clear();
    for (int k = 0; k < count && bc.dist[k] <= reach; k++) cand_.push_back(bc.list[k]);
  };
  if (usecache && dlen <= skin) {
    if (count != -1) {
      double a[3], b[3];
      sub3(p0, bc.ref, a);
      sub3(p1, bc.ref, b);
      const double r = std::sqrt(std::max(dot3(a, a), dot3(b, b)));
      if (r > skin) count = -1;    // moved out of the list's reach: rebuild
      else if (count >= 0) return from_list(r);
    }
    if (count == -1) {
      // rebuild at p0: all triangles within radius + skin, nearest first
      copy3(p0, bc.ref);
      const double rl = (radius + skin) * (1.0 + 1e-8);
      const double lo[3] = {p0[0] - rl, p0[1] - rl, p0[2] - rl};
      const double hi[3] = {p0[0] + rl, p0[1] + rl, p0[2] + rl};
      index_.query(lo, hi, cand_);
      int n = 0;
      for (int t : cand_) {
        double q[3];
        int f;
        const double dd = std::sqrt(closest_point(tri_[t], p0, q, f));
        if (dd > rl) continue;
        if (n == BeadCache::KMAX) {    // too many: the grid index until the bead moved the skin
          n = -2;
          break;
        }
        int k = n++;
        for (; k > 0 && bc.dist[k - 1] > dd; k--) {
          bc.dist[k] = bc.dist[k - 1];
          bc.list[k] = bc.list[k - 1];
        }
        bc.dist[k] = dd;
        bc.list[k] = t;
      }
      count = n;
      if (n >= 0) return from_list(dlen);
    }
  }
  double lo[3], hi[3];
  for (int c = 0; c < 3; c++) {
    lo[c] = std::min(p0[c], p1[c]) - R;
    hi[c] = std::max(p0[c], p1[c]) + R;
  }
  index_.query(lo, hi, cand_);
}

/* ----------------------------------------------------------------------
   a bead impact on a turning wall at time tc, body position pc: the bead's velocity and spin
   become its world ones (those of the step with the changes so far) relative to the wall's
   at the touch, in the body frame (vin, win; the step's chord values are kept in vkeep, wkeep);
   touch_done then puts the impact's change on the chord for the rest of the step and, turned
   with the pose at tc, on the world velocity and spin (the frame row), which step_to_world
   returns
------------------------------------------------------------------------- */

namespace {

void touch_velocity(const WallStep &st, double *fs, double tc, const double pc[3], double v[3],
                    double w[3], double Rc[3][3], double vkeep[3], double wkeep[3], double vin[3],
                    double win[3])
{
  const WallMotion &motion = *st.motion;
  double d[3], vw[3], ww[3], xw[3], vs[3], W[3];
  copy3(v, vkeep);
  copy3(w, wkeep);
  sub3(vkeep, &fs[FSBVX], d);
  rotate_vector(st.R, d, vw);
  add3(&fs[FSVX], vw, vw);
  sub3(wkeep, &fs[FSBWX], d);
  rotate_vector(st.R, d, ww);
  add3(&fs[FSWX], ww, ww);
  motion.rotation(tc, Rc);
  motion.to_world(tc, pc, xw);
  motion.surface_velocity(xw, vs);
  motion.angular_velocity(W);
  sub3(vw, vs, d);
  unrotate_vector(Rc, d, vin);
  sub3(ww, W, d);
  unrotate_vector(Rc, d, win);
  copy3(vin, v);
  copy3(win, w);
}

void touch_done(double *fs, double v[3], double w[3], const double Rc[3][3], const double vkeep[3],
                const double wkeep[3], const double vin[3], const double win[3])
{
  double dv[3], dw[3], g[3];
  sub3(v, vin, dv);
  sub3(w, win, dw);
  add3(vkeep, dv, v);
  add3(wkeep, dw, w);
  add3(&fs[FSBVX], dv, &fs[FSBVX]);
  add3(&fs[FSBWX], dw, &fs[FSBWX]);
  rotate_vector(Rc, dv, g);
  add3(&fs[FSVX], g, &fs[FSVX]);
  rotate_vector(Rc, dw, g);
  add3(&fs[FSWX], g, &fs[FSWX]);
}

}    // namespace

double WallSweep::sweep(SweepBead &b, BeadCache &bc, double p0[3], double tau, double dt,
                        const WallStep *turning, ImpactHooks &hooks)
{
  const double R = b.radius * rfac;
  const double m = b.mass, I = 0.4 * m * b.radius * b.radius;
  double d[3];
  int nb = 0;
  for (; nb < MAXBOUNCE && tau > 0.0; nb++) {
    scale3(dt * tau, b.v, d);
    *b.travel += len3(d);    // each leg swept (an upper bound of the path)
    candidates(bc, p0, d, R, b.radius);
    double sbest = 2.0;
    int kbest = -1;
    for (int t : cand_) {
      double s;
      // the first touch; of equal ones the lowest triangle (whatever the candidates' order)
      if (sweep_sphere(tri_[t], p0, d, R, s) && (s < sbest || (s == sbest && t < kbest))) {
        sbest = s;
        kbest = t;
      }
    }
    if (kbest < 0) break;
    double pc[3], c[3], n[3];
    copy3(p0, pc);
    axpy3(sbest, d, pc);
    int feat;
    closest_point(tri_[kbest], pc, c, feat);
    sub3(pc, c, n);
    if (normalize3(n) <= 0.0) {
      copy3(tri_[kbest].n, n);
      if (dot3(d, n) > 0.0) scale3(-1.0, n, n);
    }
    // a turning wall: the impact acts on the velocity relative to the wall at the touch
    double Rc[3][3], vkeep[3], wkeep[3], vin[3], win[3];
    if (turning)
      touch_velocity(*turning, b.frame, turning->t0 + dt * (1.0 - tau + sbest * tau), pc, b.v,
                     b.omega, Rc, vkeep, wkeep, vin, win);
    const double vn = -dot3(b.v, n);
    hooks.touch(kbest, vn);
    const double en = restitution(vn, b.vy);
    const ImpactResult res = impact(m, b.radius, I, n, b.v, b.omega, en, friction);
    if (turning) touch_done(b.frame, b.v, b.omega, Rc, vkeep, wkeep, vin, win);
    hooks.impulse(kbest, res.J, turning ? Rc : nullptr);
    copy3(pc, p0);
    tau *= (1.0 - sbest);
    if (tau <= 0.0) break;
  }
  if (nb == MAXBOUNCE) tau = 0.0;    // trapped in a corner: stay at the last contact
  scale3(dt * std::max(tau, 0.0), b.v, d);
  add3(p0, d, b.x);
  return std::max(tau, 0.0);
}

// the clearance row of rod_far (wall_sweep.h) rebuilt: the largest distance h of the legs' ends
// from their centre c, and the nearest rod edge to c within h + R + skin
bool WallSweep::rod_far_rebuild(double *rc, const double a0[3], const double a1[3],
                                const double b0[3], const double b1[3], double travel_i,
                                double travel_j, double tag, double R, double v2)
{
  const double *pt[4] = {a0, a1, b0, b1};
  auto spread = [&](const double c[3]) {
    double h2 = 0.0;
    for (auto p : pt) {
      double g[3];
      sub3(p, c, g);
      h2 = std::max(h2, dot3(g, g));
    }
    return std::sqrt(h2);
  };
  const double gmin = std::max(2e-6 * R, std::sqrt(v2) / 150.0);
  double c[3];
  for (int k = 0; k < 3; k++) c[k] = 0.25 * (pt[0][k] + pt[1][k] + pt[2][k] + pt[3][k]);
  const double h = spread(c);
  const double S = h + R + skin;
  const double lo[3] = {c[0] - S, c[1] - S, c[2] - S}, hi[3] = {c[0] + S, c[1] + S, c[2] + S};
  index_.query(lo, hi, cand_);
  double clear = S;    // the grid lists every triangle within S of c
  for (int t : cand_) {
    if (outside_box(t, lo, hi)) continue;
    for (int e = 0; e < 3; e++) {
      if (!rodedge_[3 * t + e]) continue;
      clear = std::min(clear, std::sqrt(point_segment(c, tri_[t].v[e], tri_[t].v[(e + 1) % 3])));
    }
  }
  copy3(c, rc);
  rc[RCLEAR] = clear;
  rc[RHALF] = h;
  rc[RCTAG] = tag;
  rc[RTI] = travel_i;
  rc[RTJ] = travel_j;
  return h + R + gmin < clear * (1.0 - 1e-9);
}

bool WallSweep::rod_first_touch(const double a0[3], const double a1[3], const double b0[3],
                                const double b1[3], const double va[3], const double vb[3],
                                double R, RodTouch &touch)
{
  double da[3], db[3];
  sub3(a1, a0, da);
  sub3(b1, b0, db);
  double lo[3], hi[3];
  for (int c = 0; c < 3; c++) {
    lo[c] = std::min({a0[c], b0[c], a1[c], b1[c]}) - R;
    hi[c] = std::max({a0[c], b0[c], a1[c], b1[c]}) + R;
  }
  index_.query(lo, hi, cand_);
  const double tol = 1e-6 * R;
  for (int c = 0; c < 3; c++) {
    lo[c] -= tol;
    hi[c] += tol;
  }
  touch = RodTouch();
  for (int t : cand_) {
    if (outside_box(t, lo, hi)) continue;    // no rod edge, or out of the rod's reach
    for (int e = 0; e < 3; e++) {
      if (!rodedge_[3 * t + e]) continue;
      const double *p = tri_[t].v[e], *q = tri_[t].v[(e + 1) % 3];
      double s, u, w;
      if (!sweep_capsule_edge(a0, b0, da, db, p, q, R, tol, s, u, w)) continue;
      if (s >= touch.s) continue;
      // a touch near a rod end is the bead's (its sweep handles it)
      if (u <= 1e-6 || u >= 1.0 - 1e-6) continue;
      double a[3], c[3], n[3];
      for (int k = 0; k < 3; k++) {
        a[k] = (1.0 - u) * (a0[k] + s * da[k]) + u * (b0[k] + s * db[k]);
        c[k] = p[k] + w * (q[k] - p[k]);
      }
      sub3(a, c, n);
      if (normalize3(n) <= 0.0) continue;    // the axis on the edge: no direction
      double vc[3];
      for (int k = 0; k < 3; k++) vc[k] = (1.0 - u) * va[k] + u * vb[k];
      if (dot3(vc, n) >= 0.0) continue;    // separating: no impulse
      touch.s = s;
      touch.u = u;
      copy3(n, touch.n);
      touch.tri = t;
    }
  }
  return touch.tri >= 0;
}

double WallSweep::rod_nearest_edge(const double a[3], const double b[3], double R, double &u,
                                   double c[3], int &k)
{
  double lo[3], hi[3];
  for (int j = 0; j < 3; j++) {
    lo[j] = std::min(a[j], b[j]) - R;
    hi[j] = std::max(a[j], b[j]) + R;
  }
  index_.query(lo, hi, cand_);
  double dbest = R;
  u = 0.0;
  c[0] = c[1] = c[2] = 0.0;
  k = -1;
  for (int t : cand_) {
    if (outside_box(t, lo, hi)) continue;
    for (int e = 0; e < 3; e++) {
      if (!rodedge_[3 * t + e]) continue;
      const double *p = tri_[t].v[e], *q = tri_[t].v[(e + 1) % 3];
      double uu, w;
      const double d = std::sqrt(segment_segment(a, b, p, q, uu, w));
      if (d >= dbest || uu <= 1e-6 || uu >= 1.0 - 1e-6) continue;
      dbest = d;
      u = uu;
      for (int j = 0; j < 3; j++) c[j] = p[j] + w * (q[j] - p[j]);
      k = t;
    }
  }
  return dbest;
}

/* ---------------------------------------------------------------------- */

bool rod_point(const double xi[3], const double xj[3], const double vi[3], const double vj[3],
               const double wi[3], const double wj[3], double mi, double mj, double Ii, double Ij,
               double u, const double c[3], double d, double R, RodPoint &p)
{
  double a[3];
  for (int k = 0; k < 3; k++) a[k] = (1.0 - u) * xi[k] + u * xj[k];
  sub3(a, c, p.n);
  if (normalize3(p.n) <= 0.0) return false;
  p.delta = R - d;
  for (int k = 0; k < 3; k++) {
    p.v[k] = (1.0 - u) * vi[k] + u * vj[k];
    p.w[k] = (1.0 - u) * wi[k] + u * wj[k];
  }
  p.m = 1.0 / rod_inverse_mass(mi, mj, u);
  p.I = 1.0 / rod_inverse_mass(Ii, Ij, u);
  return true;
}

void hertz_wall_force(const HertzDamping &damping, double estar, double friction, double R,
                      double m, double I, const double n[3], double delta, const double v[3],
                      const double w[3], double vimpact, double vy, double dt, double F[3],
                      double T[3])
{
  const double vn = dot3(v, n);
  const double en = restitution(vimpact, vy);
  const double kn = hertz_stiffness(estar, R);
  // never pulls: the clamped force is also the friction's normal force
  const double Fn = hertz_normal_force(kn, m, damping.alpha(en), delta, vn);
  // Coulomb friction on the slip of the contact point, capped to stop the slip in one step
  double rc[3], ut[3], Ft[3] = {0.0, 0.0, 0.0}, Tl[3];
  const double slip = contact_slip(R, n, v, w, rc, ut);
  coulomb_force(Fn, friction, slip, ut, 1.0 / m + R * R / I, dt, Ft);
  cross3(rc, Ft, Tl);
  // the complete local force and torque, added once
  for (int k = 0; k < 3; k++) {
    F[k] += Fn * n[k] + Ft[k];
    T[k] += Tl[k];
  }
}

HertzStart hertz_start(const HertzDamping &damping, double estar, double m, double R, double vin,
                       double vy, double core, double dt)
{
  HertzStart h{};
  h.tc = hertz_contact_time(m, R, estar, vin);
  h.need = h.tc / HERTZ_STEPS;
  h.coarse = dt > h.need * (1.0 + 1e-12);
  h.en = restitution(vin, vy);
  h.below_emin = h.en < damping.emin();
  if (h.below_emin) return h;
  h.top = damping.max_overlap(damping.alpha(h.en)) *
      hertz_overlap_scale(m, hertz_stiffness(estar, R), vin);
  h.beyond_core = h.top > (1.0 - core) * R;
  h.fit = std::floor(100.0 * (1.0 - 1.05 * h.top / R)) / 100.0;
  return h;
}

/* ----------------------------------------------------------------------
   moving walls. A step from t0 to t1: the bead's straight world motion x - dt v -> x becomes
   the straight body-frame motion between its body positions at t0 and t1 (exact for a
   translation; for a rotation the chord of the relative path), with the velocity of that
   motion; the spin is taken relative to the wall's and turned into the frame of the step's
   middle (R). Afterwards the position comes back from the pose at t1, the changes of velocity
   and spin (the impacts) turned back likewise. A translation adds and subtracts V only.
------------------------------------------------------------------------- */

void step_to_body(const WallMotion &m, const double R[3][3], double t0, double t1, double dt,
                  double x[3], double v[3], double w[3], double *fs)
{
  const double *V = m.velocity();
  if (!m.rotating()) {
    m.to_body(t1, x, x);
    for (int k = 0; k < 3; k++) v[k] -= V[k];
    return;
  }
  double W[3];
  m.angular_velocity(W);
  double p0[3], b0[3], b1[3], r[3];
  copy3(v, &fs[FSVX]);
  copy3(w, &fs[FSWX]);
  for (int k = 0; k < 3; k++) p0[k] = x[k] - dt * v[k];
  m.to_body(t0, p0, b0);
  m.to_body(t1, x, b1);
  copy3(b1, x);
  for (int k = 0; k < 3; k++) v[k] = (b1[k] - b0[k]) / dt;
  sub3(w, W, r);
  unrotate_vector(R, r, w);
  copy3(v, &fs[FSBVX]);
  copy3(w, &fs[FSBWX]);
}

void step_to_world(const WallMotion &m, const double R[3][3], double t1, double x[3], double v[3],
                   double w[3], const double *fs)
{
  const double *V = m.velocity();
  if (!m.rotating()) {
    m.to_world(t1, x, x);
    for (int k = 0; k < 3; k++) v[k] += V[k];
    return;
  }
  double d[3], dw[3];
  m.to_world(t1, x, x);
  sub3(v, &fs[FSBVX], d);
  rotate_vector(R, d, dw);
  add3(&fs[FSVX], dw, v);
  sub3(w, &fs[FSBWX], d);
  rotate_vector(R, d, dw);
  add3(&fs[FSWX], dw, w);
}

void instant_to_body(const WallMotion &m, const double R[3][3], double t, double x[3],
                     double v[3], double w[3], double *f, double *tq, double *fs)
{
  copy3(x, &fs[FSX]);
  copy3(v, &fs[FSVX]);
  copy3(w, &fs[FSWX]);
  double vs[3], r[3];
  m.surface_velocity(x, vs);
  m.to_body(t, x, x);
  sub3(v, vs, r);
  if (!m.rotating()) {
    copy3(r, v);
    return;
  }
  double W[3];
  m.angular_velocity(W);
  unrotate_vector(R, r, v);
  sub3(w, W, r);
  unrotate_vector(R, r, w);
  if (f) {
    unrotate_vector(R, f, f);
    unrotate_vector(R, tq, tq);
  }
}

void instant_to_world(const WallMotion &m, const double R[3][3], double x[3], double v[3],
                      double w[3], double *f, double *tq, const double *fs)
{
  copy3(&fs[FSX], x);
  copy3(&fs[FSVX], v);
  copy3(&fs[FSWX], w);
  if (m.rotating() && f) {
    rotate_vector(R, f, f);
    rotate_vector(R, tq, tq);
  }
}

}    // namespace vf
