// Drag laws and rotational torque (docs/fix_cfd_drag.md).
#include "fluid_drag.h"

#include "vec3.h"

#include <algorithm>
#include <cmath>

namespace vf {

double bead_reynolds(double rho, double mu, double D, const double vrel[3])
{
  return mu > 0.0 ? rho * D * len3(vrel) / mu : 0.0;
}

// Seed eq. 28-29 with theta the angle between V_rel and the rod (0 = axial flow). As printed, the
// coefficient labelled C_Dn grows with cos(theta) and the one labelled C_Dt with sin(theta): a
// normal drag that vanishes in cross flow. The labels are swapped (docs/fix_cfd_drag.md): the
// sin(theta) law is the normal one (cross flow, Re = 1: 11.4, a cylinder 11), the cos(theta) law
// the tangential skin friction.
double paper_cdn(double Re, double theta)    // printed as eq. 29
{
  const double s = std::max(0.0, std::sin(theta));
  return 0.811 * std::pow(s, 1.395) + 10.593 * std::pow(Re, -0.847) * std::pow(s, 0.895);
}

double paper_cdt(double Re, double theta)    // printed as eq. 28
{
  const double c = std::max(0.0, std::cos(theta)), s2 = std::max(0.0, std::sin(2.0 * theta));
  return 0.9 * std::pow(Re, -0.316) * std::pow(c, 1.355) + 0.078 * std::pow(s2, 1.12);
}

// The same coefficients from c = cos(theta) without trigonometric calls, every power as
// exp(a ln x) of three logarithms (ln Re, ln sin, ln cos): 3 log + 4 exp instead of 6 pow, acos
// and 3 sin/cos (the fix's cost, docs/performance.md); agrees with paper_cdn/paper_cdt to
// ~1e-15 relative (tests/test_drag_kernels.py).
void paper_coefficients(double Re, double c, double &cdn, double &cdt)
{
  constexpr double LN2 = 0.6931471805599453094;
  c = std::min(1.0, std::max(0.0, c));
  const double s2 = (1.0 - c) * (1.0 + c);    // sin^2(theta), accurate near c = 1
  const double lR = std::log(Re);
  const double ls = s2 > 0.0 ? 0.5 * std::log(s2) : 0.0;    // ln sin(theta)
  const double lc = c > 0.0 ? std::log(c) : 0.0;             // ln cos(theta)
  // normal (printed eq. 29): 0.811 s^1.395 + 10.593 Re^-0.847 s^0.895
  cdn = s2 > 0.0 ? 0.811 * std::exp(1.395 * ls) + 10.593 * std::exp(0.895 * ls - 0.847 * lR) : 0.0;
  // tangential (printed eq. 28): 0.9 Re^-0.316 c^1.355 + 0.078 sin(2 theta)^1.12, sin 2theta = 2 s c
  cdt = 0.0;
  if (c > 0.0) {
    cdt = 0.9 * std::exp(1.355 * lc - 0.316 * lR);
    if (s2 > 0.0) cdt += 0.078 * std::exp(1.12 * (LN2 + ls + lc));
  }
}

// measured cotton fibers: 10.35 Re^-0.825 below Re = 0.8, 10.8 Re^-0.876 above (fitted on
// 0.07 < Re < 0.8 and 0.8 < Re < 3; extrapolated outside, see the doc page)
double cotton_cd(double Re)
{
  return Re < 0.8 ? 10.35 * std::pow(Re, -0.825) : 10.8 * std::pow(Re, -0.876);
}

// ---------------------------------------------------------------------------- fiber laws
// A fiber law is a class with the gains of F = k_n V_n + k_t V_t (and the stiffness when
// asked) and the traits the fix needs; fiber_force
// below does the rest. `linear`: the gains do not depend on |V| and are evaluated at V = 0 too
// (a stiffness at rest); otherwise no force and no stiffness at V = 0 (C_D V -> 0).
namespace {

struct FiberState {
  double rho, mu, D, l, Lf, V, Re;
  const double *vrel, *t;
};

// slender-body resistive force theory per unit length, with the end constants cn, ct
// (0 for leading order); Lf = 2 l_s
inline void slender_gains(const FiberState &s, double cn, double ct, double &kn, double &kt,
                          double *stiff)
{
  const double lg = std::log(s.Lf / s.D);
  kn = 4.0 * PI * s.mu * s.l / (lg + cn);
  kt = 2.0 * PI * s.mu * s.l / (lg + ct);
  if (stiff) *stiff = std::max(kn, kt);    // linear in V: the Jacobian is kn, kt itself
}

// F = 1/2 rho C D l |V| V_{n,t} (seed eq. 26-27); stiffness (1 + slope) max(kn, kt)
inline void drag_gains(const FiberState &s, double cdn, double cdt, double slope, double &kn,
                       double &kt, double *stiff)
{
  kn = 0.5 * s.rho * cdn * s.D * s.l * s.V;
  kt = 0.5 * s.rho * cdt * s.D * s.l * s.V;
  if (stiff) *stiff = (1.0 + slope) * std::max(kn, kt);
}

struct PaperDrag {
  static constexpr double re_lo = 1e-3, re_hi = 1e3;    // where eq. 28-29 are checked
  static constexpr bool linear = false, slender = false;
  static void gains(const FiberState &s, double &kn, double &kt, double *stiff)
  {
    // 1 + slope: the measured bound of the Jacobian with its angular terms
    double cdn, cdt;
    paper_coefficients(std::max(s.Re, 1e-300), std::min(1.0, std::fabs(dot3(s.vrel, s.t)) / s.V),
                       cdn, cdt);
    drag_gains(s, cdn, cdt, PAPER_STIFFNESS_FACTOR - 1.0, kn, kt, stiff);
  }
};

struct StokesDrag {
  static constexpr double re_lo = 0.0, re_hi = 1.0;    // slender-body theory, Re_p << 1
  static constexpr bool linear = true, slender = true;
  static void gains(const FiberState &s, double &kn, double &kt, double *stiff)
  {
    slender_gains(s, 0.0, 0.0, kn, kt, stiff);
  }
};

struct StokesRftDrag : StokesDrag {
  static void gains(const FiberState &s, double &kn, double &kt, double *stiff)
  {
    slender_gains(s, 0.5, -0.5, kn, kt, stiff);
  }
};

struct CottonDrag {
  static constexpr double re_lo = 0.07, re_hi = 3.0;    // the fits' data
  static constexpr bool linear = false, slender = false;
  static void gains(const FiberState &s, double &kn, double &kt, double *stiff)
  {
    // C_Dt = C_Dn / 2, no angular dependence; slope = d ln(C_D V) / d ln V exactly
    const double Rs = std::max(s.Re, 1e-300);
    const double cdn = cotton_cd(Rs);
    drag_gains(s, cdn, 0.5 * cdn, 1.0 - (Rs < 0.8 ? 0.825 : 0.876), kn, kt, stiff);
  }
};

template <class Law>
double fiber_force(double rho, double mu, double D, double l, double Lf, const double vrel[3],
                   const double t[3], double F[3], double *stiff)
{
  const double V = len3(vrel);
  const double Re = mu > 0.0 ? rho * D * V / mu : 0.0;    // bead_reynolds, with V
  if (stiff) *stiff = 0.0;
  if (V == 0.0 && !Law::linear) return 0.0;    // C_D V -> 0 as V -> 0: no force, no stiffness
  double vt[3], vn[3];
  scale3(dot3(vrel, t), t, vt);    // V_t = (V.s) s
  sub3(vrel, vt, vn);              // V_n = V - V_t
  double kn, kt;                   // F = kn V_n + kt V_t
  Law::gains(FiberState{rho, mu, D, l, Lf, V, Re, vrel, t}, kn, kt, stiff);
  if (V == 0.0) return 0.0;
  for (int d = 0; d < 3; d++) F[d] += kn * vn[d] + kt * vt[d];
  return Re;
}

template <class Law> DragLaw fiber_law(const char *name, const char *description)
{
  return {name, description, Law::re_lo, Law::re_hi, true, Law::slender, &fiber_force<Law>};
}

// the sphere law as a drag law: no axis, no carried length
double sphere_force(double rho, double mu, double D, double, double, const double vrel[3],
                    const double *, double F[3], double *stiff)
{
  if (stiff) *stiff = 0.0;
  return sphere_drag(rho, mu, D, vrel, F, stiff);
}

}    // namespace

const Registry<DragLaw> &drag_laws()
{
  static const Registry<DragLaw> table(
      "drag law",
      {fiber_law<PaperDrag>("paper", "the seed's eq. 26-29 (labels of eq. 28-29 swapped), for "
                                     "Re_p ~ 20"),
       fiber_law<StokesDrag>("stokes", "slender-body theory, leading order: 4 pi mu l / "
                                       "ln(L_f/D) normal, half of it axial"),
       fiber_law<StokesRftDrag>("stokes/rft",
                                "resistive force theory with the end corrections +-1/2"),
       fiber_law<CottonDrag>("cotton", "measured drag of single cotton fibers, C_Dt = C_Dn / 2"),
       // below the drag crisis
       {"sphere", "Schiller-Naumann drag of a sphere of diameter D (isotropic)", 0.0, 2e5, false,
        false, &sphere_force}});
  return table;
}

double sphere_drag(double rho, double mu, double D, const double vrel[3], double F[3],
                   double *stiff)
{
  const double V = len3(vrel);
  const double Re = bead_reynolds(rho, mu, D, vrel);
  // F = 3 pi mu D V f(Re), f = 1 + 0.15 Re^0.687 (Schiller-Naumann) = C_D Re / 24
  double k, slope;    // slope = d ln k / d ln V: the Jacobian along V_rel is k (1 + slope)
  if (Re < 1000.0) {
    const double c = 0.15 * std::pow(Re, 0.687);
    k = 3.0 * PI * mu * D * (1.0 + c);
    slope = 0.687 * c / (1.0 + c);
  } else {
    k = 0.5 * rho * 0.44 * (PI * D * D / 4.0) * V;
    slope = 1.0;
  }
  for (int d = 0; d < 3; d++) F[d] += k * vrel[d];
  if (stiff) *stiff = (1.0 + slope) * k;
  return Re;
}

// ---------------------------------------------------------------------------- torque laws
namespace {

struct NoTorque {
  static constexpr bool acts = false;
  static double stiffness(double, double, double) { return 0.0; }
};

struct StokesTorque {
  static constexpr bool acts = true;
  static double stiffness(double mu, double D, double) { return PI * mu * D * D * D; }
};

struct LukerchenkoTorque {
  static constexpr bool acts = true;
  static double stiffness(double mu, double D, double Re_p)
  {
    double k = PI * mu * D * D * D;
    k *= 1.0 + 0.0044 * std::sqrt(std::max(0.0, Re_p));
    return k;
  }
};

template <class Law> TorqueLaw torque_law(const char *name, const char *description)
{
  return {name, description, Law::acts, &Law::stiffness};
}

}    // namespace

const Registry<TorqueLaw> &torque_laws()
{
  static const Registry<TorqueLaw> table(
      "torque law",
      {torque_law<NoTorque>("no", "no rotational drag torque"),
       torque_law<StokesTorque>("stokes", "Stokes rotlet M = pi mu D^3 W (seed eq. 30, Re -> 0)"),
       torque_law<LukerchenkoTorque>("lukerchenko", "the seed's eq. 30 with the finite-Re factor "
                                                    "1 + 0.0044 Re_p^(1/2)")});
  return table;
}

void rotational_torque(const TorqueLaw &law, double mu, double D, double Re_p, const double W[3],
                       double M[3])
{
  // rho/64 C_w D^5 |W| W with C_w = 64 pi / Re_w, Re_w = rho D^2 |W| / mu: pi mu D^3 W (eq. 30)
  const double k = torque_stiffness(law, mu, D, Re_p);
  for (int d = 0; d < 3; d++) M[d] += k * W[d];
}

}    // namespace vf
