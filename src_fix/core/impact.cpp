#include "impact.h"
#include "vec3.h"

#include <algorithm>
#include <cmath>

namespace vf {

const Registry<WallModel> &wall_models()
{
  static const Registry<WallModel> table(
      "wall model",
      {{"impulse", "hard impact: restitution (Thornton) and Coulomb friction as one impulse",
        WallContact::IMPULSE},
       {"hertz", "soft Hertz spring-dashpot with the same restitution and Coulomb friction",
        WallContact::HERTZ}});
  return table;
}

double equivalent_modulus(const ImpactMaterial &m)
{
  return 1.0 / ((1.0 - m.nu_wall * m.nu_wall) / m.E_wall + (1.0 - m.nu_bead * m.nu_bead) / m.E_bead);
}

double yield_velocity_sphere(double yield, double Estar, double rho)
{
  return 1.56 * std::sqrt(std::pow(yield, 5) / (std::pow(Estar, 4) * rho));
}

double yield_velocity_mass(double yield, double Estar, double R, double mass)
{
  return std::sqrt(std::pow(PI, 5) * R * R * R * std::pow(yield / Estar, 4) * yield /
                   (30.0 * mass));
}

double restitution(double vn, double vy)
{
  if (vn <= vy) return 1.0;
  const double r = vy / vn;    // Thornton (1997), docs/fix_wall_mesh.md
  return std::sqrt(6.0 * std::sqrt(3.0) / 5.0) * std::sqrt(1.0 - r * r / 6.0) *
      std::pow(r / (r + 2.0 * std::sqrt(6.0 / 5.0 - r * r / 5.0)), 0.25);
}

double contact_slip(double R, const double n[3], const double v[3], const double w[3],
                    double rc[3], double ut[3])
{
  double wxr[3], u[3];
  scale3(-R, n, rc);
  cross3(w, rc, wxr);
  add3(v, wxr, u);
  copy3(u, ut);
  axpy3(-dot3(u, n), n, ut);
  return len3(ut);
}

ImpactResult impact(double m, double R, double I, const double n[3], double v[3], double w[3],
                    double en, double friction)
{
  ImpactResult res{{0, 0, 0}, 0};
  const double vn = dot3(v, n);
  if (vn >= 0.0) return res;
  const double Jn = -(1.0 + en) * m * vn;    // eq. 33
  double rc[3], ut[3];
  const double slip = contact_slip(R, n, v, w, rc, ut);
  const double kt = 1.0 / m + R * R / I;    // tangential compliance of the contact point
  double Jt[3] = {0, 0, 0};
  if (slip > 0.0) {
    const double Jstick = slip / kt;
    if (Jstick <= friction * Jn) {
      scale3(-1.0 / kt, ut, Jt);    // sticking: slip removed, eq. 38-39
      res.sliding = 0;
    } else {
      scale3(-friction * Jn / slip, ut, Jt);    // sliding: Coulomb, eq. 34-35
      res.sliding = 1;
    }
  }
  for (int k = 0; k < 3; k++) res.J[k] = Jn * n[k] + Jt[k];
  axpy3(1.0 / m, res.J, v);
  double dw[3];
  cross3(rc, Jt, dw);
  axpy3(1.0 / I, dw, w);
  return res;
}

ImpactResult rod_impact(double mi, double mj, double Ii, double Ij, double u, double R,
                        const double n[3], double vi[3], double vj[3], double wi[3], double wj[3],
                        double en, double friction)
{
  const double ms = 1.0 / rod_inverse_mass(mi, mj, u), Is = 1.0 / rod_inverse_mass(Ii, Ij, u);
  double vc[3], wc[3];
  for (int k = 0; k < 3; k++) {
    vc[k] = (1.0 - u) * vi[k] + u * vj[k];
    wc[k] = (1.0 - u) * wi[k] + u * wj[k];
  }
  const ImpactResult res = impact(ms, R, Is, n, vc, wc, en, friction);
  // spin impulse about the axis point: (-R n) x J_t = (-R n) x J (the normal part drops)
  double rc[3], L[3];
  scale3(-R, n, rc);
  cross3(rc, res.J, L);
  axpy3((1.0 - u) / mi, res.J, vi);
  axpy3(u / mj, res.J, vj);
  axpy3((1.0 - u) / Ii, L, wi);
  axpy3(u / Ij, L, wj);
  return res;
}

double hertz_stiffness(double Estar, double R)
{
  return 4.0 / 3.0 * Estar * std::sqrt(R);
}

double hertz_normal_force(double k, double m, double alpha, double delta, double vn)
{
  const double root = std::sqrt(delta);    // d^1.5 = d root, d^0.25 = sqrt(root)
  return std::max(0.0, k * delta * root - alpha * std::sqrt(m * k) * std::sqrt(root) * vn);
}

double hertz_overlap_scale(double m, double k, double V)
{
  return std::pow(m * V * V / k, 0.4);
}

double hertz_contact_time(double m, double R, double Estar, double V)
{
  return 2.87 * std::pow(m * m / (R * Estar * Estar * V), 0.2);
}

void coulomb_force(double Fn, double friction, double slip, const double ut[3], double kt,
                   double dt, double Ft[3])
{
  if (slip <= 0.0) return;
  const double mag = std::min(friction * Fn, slip / (kt * dt));
  axpy3(-mag / slip, ut, Ft);    // adds (-mag / slip) ut[k] to Ft[k]
}

double HertzDamping::rebound(double alpha, double *xmax)
{
  // x'' = -max(0, x^1.5 + alpha x^0.25 x'), x(0) = 0, x'(0) = 1; RK4 until x returns to 0
  auto acc = [alpha](double x, double v) {
    const double root = std::sqrt(std::max(x, 0.0));    // x^1.5 = x root, x^0.25 = sqrt(root)
    return -std::max(0.0, x * root + alpha * std::sqrt(root) * v);
  };
  double x = 0.0, v = 1.0, top = 0.0;
  const double h = 2e-4;
  if (xmax) *xmax = 0.0;
  for (int step = 0; step < 200000; step++) {
    const double k1x = v, k1v = acc(x, v);
    const double k2x = v + 0.5 * h * k1v, k2v = acc(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
    const double k3x = v + 0.5 * h * k2v, k3v = acc(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
    const double k4x = v + h * k3v, k4v = acc(x + h * k3x, v + h * k3v);
    const double xn = x + h / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
    const double vn = v + h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
    top = std::max(top, xn);
    if (xmax) *xmax = top;
    if (step > 0 && xn <= 0.0) {
      // linear interpolation of v at x = 0
      const double f = x / (x - xn);
      return -(v + f * (vn - v));
    }
    x = xn;
    v = vn;
  }
  return 0.0;
}

HertzDamping::HertzDamping()
{
  // alpha in [0, 4]: e from 1 down to 0.057 (emin)
  for (int k = 0; k <= 160; k++) {
    const double a = 0.025 * k;
    double top;
    const double e = rebound(a, &top);
    al.push_back(a);
    ee.push_back(k == 0 ? 1.0 : e);
    xm.push_back(top);
  }
}

double HertzDamping::alpha(double e) const
{
  if (e >= 1.0) return 0.0;
  if (e <= ee.back()) return al.back();
  // ee decreases with alpha: find the bracket and interpolate
  size_t k = 1;
  while (k < ee.size() && ee[k] > e) k++;
  const double f = (ee[k - 1] - e) / (ee[k - 1] - ee[k]);
  return al[k - 1] + f * (al[k] - al[k - 1]);
}

double HertzDamping::max_overlap(double a) const
{
  if (a <= 0.0) return xm.front();
  if (a >= al.back()) return xm.back();
  const double s = a / (al[1] - al[0]);
  const size_t k = std::min((size_t) s, al.size() - 2);
  const double f = s - (double) k;
  return xm[k] + f * (xm[k + 1] - xm[k]);
}

}    // namespace vf
