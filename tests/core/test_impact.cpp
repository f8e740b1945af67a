// Core unit tests of the impact laws (src_fix/core/impact.*), against closed forms:
//  - Thornton's restitution e_n(V_y/V_n): 1 up to V_y, continuous there (1e-12), the closed form
//    of the law written out here (1e-12), decreasing, and e_n -> (6 sqrt 3 / 5)^(1/2)
//    (2 sqrt(6/5))^(-1/4) r^(1/4) = 1.185 r^(1/4) at high speed (r = V_y/V_n; 1e-3 at r = 1e-6);
//  - E* (seed eq. 37) and the yield velocity of a solid sphere from its density and from its mass
//    (the two forms agree to 0.03 %: 1.56 is pi^2/sqrt(40) = 1.5605 rounded);
//  - the instantaneous sphere impact: v_n' = -e_n v_n, sticking below the critical slip
//    |u_t| = (1 + m R^2/I) f (1 + e_n) |v_n| (7/2 for a solid sphere: seed eq. 40) with the
//    contact point's slip removed, sliding above with |J_t| = f J_n against the slip; linear
//    momentum J and angular momentum about the contact point conserved, no energy gained
//    (all 1e-12 relative);
//  - the rod impact: at u = 0 the sphere law on bead i; at any u the contact point's normal
//    velocity is reversed with e_n, momentum and angular momentum about the contact point
//    conserved (1e-12);
//  - Hertz: F = k d^1.5 with k = 4/3 E* sqrt(R) is minus the derivative of 2/5 k d^2.5
//    (central differences, 1e-8), the elastic dimensionless rebound e = 1 (1e-6) with the
//    largest overlap (5/4)^(2/5) (1e-4), alpha(e) inverted back to e (2e-3), the contact time
//    2.87 (m^2/(R E*^2 V))^(1/5) against an integration of m d'' = -k d^1.5 (0.5 %);
//  - Coulomb friction: f F_n against the slip, capped at slip / (k_t dt).
#include "check.h"
#include "impact.h"
#include "vec3.h"

#include <cmath>

using namespace vf;
using vf_test::uniform;

namespace {

void unit(double u[3])
{
  do {
    for (int d = 0; d < 3; d++) u[d] = uniform(-1.0, 1.0);
  } while (len3(u) < 0.1 || len3(u) > 1.0);
  normalize3(u);
}

double thornton(double r)
{
  return std::sqrt(6.0 * std::sqrt(3.0) / 5.0) * std::sqrt(1.0 - r * r / 6.0) *
      std::pow(r / (r + 2.0 * std::sqrt(6.0 / 5.0 - r * r / 5.0)), 0.25);
}

void test_restitution()
{
  const double vy = 0.37;
  CHECK(restitution(0.1, vy) == 1.0);
  CHECK(restitution(vy, vy) == 1.0);
  CHECK_REL(restitution(vy * (1.0 + 1e-13), vy), 1.0, 1e-12);    // continuous at V_y
  CHECK_REL(thornton(1.0), 1.0, 1e-14);
  double prev = 1.0;
  for (double vn = 1.01 * vy; vn < 1e4 * vy; vn *= 1.3) {
    const double e = restitution(vn, vy);
    CHECK_REL(e, thornton(vy / vn), 1e-12);
    CHECK(e < prev && e > 0.0);
    prev = e;
  }
  const double c = std::sqrt(6.0 * std::sqrt(3.0) / 5.0) / std::pow(2.0 * std::sqrt(1.2), 0.25);
  CHECK_REL(c, 1.185, 1e-3);
  CHECK_REL(restitution(vy / 1e-6, vy), c * std::pow(1e-6, 0.25), 1e-3);
  CHECK_REL(restitution(vy / 1e-10, vy), c * std::pow(1e-10, 0.25), 1e-5);
}

void test_materials()
{
  ImpactMaterial m;
  const double Es = equivalent_modulus(m);
  CHECK_REL(Es, 1.0 / ((1 - 0.22 * 0.22) / 320e9 + 1.0 / 8e9), 1e-14);
  // solid sphere: m = rho 4/3 pi R^3 makes the two forms agree up to 1.56 vs pi^2/sqrt(40)
  const double R = 1e-5, mass = m.rho * 4.0 / 3.0 * PI * R * R * R;
  const double v1 = yield_velocity_sphere(m.yield, Es, m.rho), v2 = yield_velocity_mass(m.yield, Es, R, mass);
  CHECK_REL(v1, v2, 5e-4);
  CHECK_REL(v2, PI * PI / std::sqrt(40.0) * std::sqrt(std::pow(m.yield, 5) / (std::pow(Es, 4) * m.rho)), 1e-12);
}

double kinetic(double m, double I, const double v[3], const double w[3])
{
  return 0.5 * m * dot3(v, v) + 0.5 * I * dot3(w, w);
}

// sphere impact: closed forms and conservation laws
void test_sphere_impact()
{
  const double m = 3e-11, R = 1e-5, I = 0.4 * m * R * R, f = 0.3;
  for (int rep = 0; rep < 200; rep++) {
    double n[3], v[3], w[3];
    unit(n);
    unit(v);
    if (dot3(v, n) > 0.0) scale3(-1.0, v, v);
    scale3(uniform(0.1, 30.0), v, v);
    unit(w);
    scale3(uniform(0.0, 3.0) * len3(v) / R, w, w);
    const double e = uniform(0.2, 1.0);
    double v0[3], w0[3], rc[3], ut0[3], ut1[3];
    copy3(v, v0), copy3(w, w0);
    const double vn = dot3(v0, n), slip0 = contact_slip(R, n, v0, w0, rc, ut0);
    const ImpactResult res = impact(m, R, I, n, v, w, e, f);
    // normal: v_n' = -e v_n (eq. 33)
    CHECK_CLOSE(dot3(v, n), -e * vn, 1e-12, len3(v0));
    // the split: sticking iff |u_t| <= (1 + m R^2 / I) f (1 + e) |v_n| (7/2 f (1 + e) |v_n|)
    const double crit = 3.5 * f * (1.0 + e) * std::fabs(vn);
    if (std::fabs(slip0 - crit) > 1e-9 * crit) CHECK(res.sliding == (slip0 > crit ? 1 : 0));
    const double slip1 = contact_slip(R, n, v, w, rc, ut1);
    double Jt[3];
    copy3(res.J, Jt);
    axpy3(-dot3(res.J, n), n, Jt);
    const double Jn = dot3(res.J, n);
    CHECK_REL(Jn, -(1.0 + e) * m * vn, 1e-12);
    if (res.sliding) {
      // Coulomb: |J_t| = f J_n, against the slip; the slip keeps its direction
      CHECK_REL(len3(Jt), f * Jn, 1e-12);
      CHECK_REL(dot3(Jt, ut0), -len3(Jt) * slip0, 1e-12);
      CHECK_REL(dot3(ut1, ut0), slip1 * slip0, 1e-12);
    } else {
      CHECK_ABS(slip1, 0.0, 1e-12 * len3(v0));    // rolling without slip (eq. 38-39)
    }
    // momentum: m dv = J; angular momentum about the contact point: I dw + (R n) x m dv = 0
    double dL[3], dv[3], rn[3], mom[3];
    for (int d = 0; d < 3; d++) {
      dv[d] = v[d] - v0[d];
      CHECK_CLOSE(m * dv[d], res.J[d], 1e-12, len3(res.J));
    }
    scale3(R, n, rn);
    cross3(rn, dv, mom);
    for (int d = 0; d < 3; d++) dL[d] = I * (w[d] - w0[d]) + m * mom[d];
    CHECK_ABS(len3(dL), 0.0, 1e-12 * m * R * len3(v0));
    CHECK(kinetic(m, I, v, w) <= kinetic(m, I, v0, w0) * (1.0 + 1e-12));
  }
  // both sides of the critical slip, normal impact speed 1: a spinning sphere
  for (double side : {0.999, 1.001}) {
    const double n[3] = {0, 0, 1}, e = 0.6, crit = 3.5 * f * (1.0 + e);
    double v[3] = {side * crit, 0, -1}, w[3] = {0, 0, 0};
    const ImpactResult res = impact(m, R, I, n, v, w, e, f);
    CHECK(res.sliding == (side > 1.0 ? 1 : 0));
    // sticking leaves the rolling speed 5/7 of the slip; sliding leaves slip - 7/2 f (1+e)
    if (side < 1.0) CHECK_REL(v[0], 5.0 / 7.0 * side * crit, 1e-12);
    else CHECK_REL(v[0], side * crit - f * (1.0 + e), 1e-12);
  }
  // receding: nothing happens
  const double n[3] = {0, 0, 1};
  double v[3] = {1, 0, 0.5}, w[3] = {1e4, 0, 0};
  const ImpactResult res = impact(m, R, I, n, v, w, 0.5, f);
  CHECK(v[2] == 0.5 && w[0] == 1e4 && len3(res.J) == 0.0);
}

void test_rod_impact()
{
  const double mi = 3e-11, mj = 5e-11, Ii = 0.4 * mi * 1e-10, Ij = 0.4 * mj * 1e-10, R = 1e-5, f = 0.3;
  for (int rep = 0; rep < 100; rep++) {
    double n[3], xi[3], xj[3], vi[3], vj[3], wi[3], wj[3];
    unit(n);
    for (int d = 0; d < 3; d++) {
      xi[d] = uniform(-1.0, 1.0) * 1e-4;
      xj[d] = uniform(-1.0, 1.0) * 1e-4;
      vi[d] = uniform(-3.0, 3.0);
      vj[d] = uniform(-3.0, 3.0);
      wi[d] = uniform(-3.0, 3.0) * 1e5;
      wj[d] = uniform(-3.0, 3.0) * 1e5;
    }
    const double u = rep == 0 ? 0.0 : uniform(0.0, 1.0), e = uniform(0.2, 1.0);
    double vc0[3], wc0[3];
    for (int d = 0; d < 3; d++) {
      vc0[d] = (1 - u) * vi[d] + u * vj[d];
      wc0[d] = (1 - u) * wi[d] + u * wj[d];
    }
    if (dot3(vc0, n) >= 0.0) {    // make it approach
      axpy3(-2.0 * dot3(vc0, n) - 0.5, n, vi);
      axpy3(-2.0 * dot3(vc0, n) - 0.5, n, vj);
      for (int d = 0; d < 3; d++) vc0[d] = (1 - u) * vi[d] + u * vj[d];
    }
    const double vi0[3] = {vi[0], vi[1], vi[2]}, vj0[3] = {vj[0], vj[1], vj[2]};
    const double wi0[3] = {wi[0], wi[1], wi[2]}, wj0[3] = {wj[0], wj[1], wj[2]};
    // the sphere law on the equivalent sphere, for comparison
    const double ms = 1.0 / rod_inverse_mass(mi, mj, u), Is = 1.0 / rod_inverse_mass(Ii, Ij, u);
    CHECK_REL(1.0 / ms, (1 - u) * (1 - u) / mi + u * u / mj, 1e-14);
    double vs[3], ws[3];
    copy3(vc0, vs), copy3(wc0, ws);
    const ImpactResult ref = impact(ms, R, Is, n, vs, ws, e, f);
    const ImpactResult res = rod_impact(mi, mj, Ii, Ij, u, R, n, vi, vj, wi, wj, e, f);
    for (int d = 0; d < 3; d++) CHECK_CLOSE(res.J[d], ref.J[d], 1e-12, len3(ref.J));
    CHECK(res.sliding == ref.sliding);
    // contact point's normal velocity reversed with e
    double vc[3];
    for (int d = 0; d < 3; d++) vc[d] = (1 - u) * vi[d] + u * vj[d];
    CHECK_CLOSE(dot3(vc, n), -e * dot3(vc0, n), 1e-12, len3(vc0));
    if (u == 0.0)
      for (int d = 0; d < 3; d++) CHECK(vj[d] == vj0[d] && wj[d] == wj0[d]);
    // momentum J and angular momentum about the contact point xc = axis point - R n
    double xc[3], P[3] = {0, 0, 0}, L[3] = {0, 0, 0};
    for (int d = 0; d < 3; d++) xc[d] = (1 - u) * xi[d] + u * xj[d] - R * n[d];
    auto add = [&](double m, double I, const double x[3], const double v1[3], const double v0[3],
                   const double w1[3], const double w0[3]) {
      double dp[3], r[3], c[3];
      for (int d = 0; d < 3; d++) dp[d] = m * (v1[d] - v0[d]);
      add3(P, dp, P);
      sub3(x, xc, r);
      cross3(r, dp, c);
      for (int d = 0; d < 3; d++) L[d] += c[d] + I * (w1[d] - w0[d]);
    };
    add(mi, Ii, xi, vi, vi0, wi, wi0);
    add(mj, Ij, xj, vj, vj0, wj, wj0);
    for (int d = 0; d < 3; d++) CHECK_CLOSE(P[d], res.J[d], 1e-12, len3(res.J));
    CHECK_ABS(len3(L), 0.0, 1e-12 * len3(res.J) * 3e-4);
  }
}

void test_hertz()
{
  const double Es = 7.9e9, R = 1e-5, m = 3e-11;
  const double k = hertz_stiffness(Es, R);
  CHECK_REL(k, 4.0 / 3.0 * Es * std::sqrt(R), 1e-14);
  for (double d : {1e-9, 1e-8, 1e-7}) {
    const double h = 1e-6 * d;
    auto energy = [&](double x) { return 0.4 * k * std::pow(x, 2.5); };
    CHECK_REL(hertz_normal_force(k, m, 0.0, d, 0.0), (energy(d + h) - energy(d - h)) / (2.0 * h), 1e-8);
    CHECK_REL(hertz_normal_force(k, m, 0.0, d, 0.0), k * std::pow(d, 1.5), 1e-12);
    // dashpot F = alpha sqrt(m k) d^(1/4) (-d'), clamped at zero when separating fast
    CHECK_REL(hertz_normal_force(k, m, 0.5, d, -2.0), k * std::pow(d, 1.5) + 0.5 * std::sqrt(m * k) * std::pow(d, 0.25) * 2.0, 1e-12);
    CHECK(hertz_normal_force(k, m, 0.5, d, 1e6) == 0.0);
  }
  // the dimensionless contact x'' = -x^1.5: rebound 1, largest overlap (5/4)^(2/5)
  double xmax;
  CHECK_REL(HertzDamping::rebound(0.0, &xmax), 1.0, 1e-6);
  CHECK_REL(xmax, std::pow(1.25, 0.4), 1e-4);
  const HertzDamping hd;
  for (double e : {0.95, 0.8, 0.5, 0.2}) {
    const double a = hd.alpha(e);
    CHECK(a > 0.0);
    CHECK_REL(HertzDamping::rebound(a), e, 2e-3);
  }
  CHECK(hd.alpha(1.0) == 0.0);
  // contact time of an elastic impact at V: integrate m d'' = -k d^1.5 (RK4, 2e5 steps)
  const double V = 5.0, tc = hertz_contact_time(m, R, Es, V);
  double x = 0.0, v = V, t = 0.0;
  const double h = tc / 2e5;
  auto acc = [&](double y) { return y > 0.0 ? -k / m * std::pow(y, 1.5) : 0.0; };
  while (t < 2.0 * tc) {
    const double k1x = v, k1v = acc(x);
    const double k2x = v + 0.5 * h * k1v, k2v = acc(x + 0.5 * h * k1x);
    const double k3x = v + 0.5 * h * k2v, k3v = acc(x + 0.5 * h * k2x);
    const double k4x = v + h * k3v, k4v = acc(x + h * k3x);
    const double xn = x + h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (t > 0.0 && xn <= 0.0) {
      t += h * x / (x - xn);
      break;
    }
    x = xn;
    t += h;
  }
  CHECK_REL(t, tc, 5e-3);
  CHECK_REL(hertz_overlap_scale(m, k, V), std::pow(m * V * V / k, 0.4), 1e-14);
}

void test_coulomb()
{
  const double ut[3] = {3e-3, -4e-3, 0.0}, slip = 5e-3, kt = 1e10, dt = 1e-9;
  double Ft[3] = {0, 0, 0};    // the law adds into it
  // f F_n below the cap: 0.3 x 1e-4 N
  coulomb_force(1e-4, 0.3, slip, ut, kt, dt, Ft);
  for (int d = 0; d < 3; d++) CHECK_CLOSE(Ft[d], -0.3 * 1e-4 * ut[d] / slip, 1e-14, 1e-5);
  // capped: one step stops the slip, slip / (k_t dt) = 5e-4 N
  Ft[0] = Ft[1] = Ft[2] = 0.0;
  coulomb_force(1.0, 0.3, slip, ut, kt, dt, Ft);
  CHECK_REL(len3(Ft), slip / (kt * dt), 1e-14);
  Ft[0] = Ft[1] = Ft[2] = 0.0;
  coulomb_force(1.0, 0.3, 0.0, ut, kt, dt, Ft);
  CHECK(len3(Ft) == 0.0);
}

}    // namespace

int main()
{
  test_restitution();
  test_materials();
  test_sphere_impact();
  test_rod_impact();
  test_hertz();
  test_coulomb();
  return vf_test::finish("test_impact");
}
