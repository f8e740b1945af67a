// Core unit tests of the fluid loads (src_fix/core/fluid_drag.*). Drag has no energy, so the
// laws are checked against their closed forms and their velocity Jacobians against central
// differences:
//  - every drag law against its closed form written out here (1e-12 relative): slender-body
//    Stokes (4 pi mu l / ln(Lf/D) normal, 2 pi mu l / ln(Lf/D) tangential; resistive-force theory
//    with +-1/2), the seed's eq. 26-29 (paper law, normal and tangential coefficients with the
//    labels swapped: docs/fix_cfd_drag.md), the cotton fit (C_Dt = C_Dn/2), Schiller-Naumann
//    for a sphere and its Stokes limit 3 pi mu D V;
//  - the drag stiffness `stiff` against the Jacobian -dF/dv by central differences (step 1e-6
//    of |V|, 1e-7 relative accuracy asked): equal to its spectral radius for the linear laws
//    (1e-6), an upper bound of it for the nonlinear ones over 1e-3 <= Re_p <= 1e5 and all
//    angles (the bound is the law's stated one: within 1e-6);
//  - rotational torque: Stokes limit M = pi mu D^3 W (1e-12), the same from the seed's eq. 30
//    written with C_w = 64 pi / Re_w, the Lukerchenko factor (1 + 0.0044 Re_p^(1/2)), and its
//    stiffness = -dM/dW by central differences (1e-8).
#include "check.h"
#include "fluid_drag.h"
#include "vec3.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

using namespace vf;
using vf_test::uniform;

namespace {

const double RHO = 1.2, MU = 1.8e-5, D = 2e-5, LSEG = 1e-4, LF = 1e-2;
const DragLaw &PAPER = drag_laws().get("paper"), &STOKES = drag_laws().get("stokes"),
              &STOKES_RFT = drag_laws().get("stokes/rft"), &COTTON = drag_laws().get("cotton"),
              &SPHERE = drag_laws().get("sphere");
const TorqueLaw &T_NONE = torque_laws().get("no"), &T_STOKES = torque_laws().get("stokes"),
                &T_LUKERCHENKO = torque_laws().get("lukerchenko");

void unit(double u[3])
{
  do {
    for (int d = 0; d < 3; d++) u[d] = uniform(-1.0, 1.0);
  } while (len3(u) < 0.1 || len3(u) > 1.0);
  normalize3(u);
}

// relative velocity of speed V at angle theta to the unit axis t
void at_angle(const double t[3], double theta, double V, double v[3])
{
  double p[3], r[3];
  unit(r);
  cross3(t, r, p);
  normalize3(p);
  for (int d = 0; d < 3; d++) v[d] = V * (std::cos(theta) * t[d] + std::sin(theta) * p[d]);
}

void split(const double v[3], const double t[3], double vn[3], double vt[3])
{
  scale3(dot3(v, t), t, vt);
  sub3(v, vt, vn);
}

double force(const DragLaw &law, const double v[3], const double t[3], double F[3],
             double *stiff = nullptr)
{
  F[0] = F[1] = F[2] = 0.0;    // the laws add to F
  return &law == &SPHERE ? sphere_drag(RHO, MU, D, v, F, stiff)
                                : fiber_drag(law, RHO, MU, D, LSEG, LF, v, t, F, stiff);
}

// spectral radius of the Jacobian -dF/dv by central differences (eigenvalues of a 3x3 real
// matrix from its characteristic cubic, complex pairs included)
double jacobian_radius(const DragLaw &law, const double v[3], const double t[3])
{
  double J[3][3];
  const double h = 1e-6 * len3(v);
  for (int c = 0; c < 3; c++) {
    double vp[3], vm[3], Fp[3], Fm[3];
    copy3(v, vp), copy3(v, vm);
    vp[c] += h, vm[c] -= h;
    force(law, vp, t, Fp);
    force(law, vm, t, Fm);
    for (int r = 0; r < 3; r++) J[r][c] = (Fp[r] - Fm[r]) / (2.0 * h);    // dF/dv; F = +k V
  }
  // det(lambda I - J) = lambda^3 - a lambda^2 + b lambda - c
  const double a = J[0][0] + J[1][1] + J[2][2];
  const double b = J[0][0] * J[1][1] - J[0][1] * J[1][0] + J[0][0] * J[2][2] - J[0][2] * J[2][0] +
      J[1][1] * J[2][2] - J[1][2] * J[2][1];
  const double c = J[0][0] * (J[1][1] * J[2][2] - J[1][2] * J[2][1]) -
      J[0][1] * (J[1][0] * J[2][2] - J[1][2] * J[2][0]) +
      J[0][2] * (J[1][0] * J[2][1] - J[1][1] * J[2][0]);
  // Durand-Kerner iteration on the monic cubic
  using cd = std::complex<double>;
  const double s = std::fabs(a) + std::sqrt(std::fabs(b)) + std::cbrt(std::fabs(c)) + 1e-300;
  cd z[3] = {cd(0.4, 0.9) * s, cd(0.4, 0.9) * s * cd(0.4, 0.9), cd(0.4, 0.9) * s * cd(-0.65, 0.72)};
  auto p = [&](cd x) { return ((x - a) * x + b) * x - c; };
  for (int it = 0; it < 500; it++)
    for (int k = 0; k < 3; k++) {
      cd den = 1.0;
      for (int m = 0; m < 3; m++)
        if (m != k) den *= z[k] - z[m];
      z[k] -= p(z[k]) / den;
    }
  double r = 0.0;
  for (const cd &x : z) r = std::max(r, std::abs(x));
  return r;
}

void test_stokes()
{
  double t[3], v[3], F[3], vn[3], vt[3], stiff;
  for (int rep = 0; rep < 20; rep++) {
    unit(t);
    at_angle(t, uniform(0.0, PI), uniform(1e-3, 2.0), v);
    split(v, t, vn, vt);
    const double lg = std::log(LF / D);
    // STOKES: slender body, STOKES_RFT: Lighthill/Gray-Hancock constants +-1/2
    for (const DragLaw *lp : {&STOKES, &STOKES_RFT}) {
      const DragLaw &law = *lp;
      const double cn = lp == &STOKES ? 0.0 : 0.5, ct = lp == &STOKES ? 0.0 : -0.5;
      const double kn = 4.0 * PI * MU * LSEG / (lg + cn), kt = 2.0 * PI * MU * LSEG / (lg + ct);
      F[0] = F[1] = F[2] = 0.0;
      const double Re = fiber_drag(law, RHO, MU, D, LSEG, LF, v, t, F, &stiff);
      CHECK_REL(Re, RHO * D * len3(v) / MU, 1e-12);
      for (int d = 0; d < 3; d++) CHECK_CLOSE(F[d], kn * vn[d] + kt * vt[d], 1e-12, kn * len3(v));
      CHECK_REL(stiff, std::max(kn, kt), 1e-12);
      CHECK_REL(jacobian_radius(law, v, t), stiff, 1e-6);    // linear law: the Jacobian itself
    }
  }
  // no relative velocity: no force, but the stiffness is there (linear law)
  const double zero[3] = {0, 0, 0};
  F[0] = F[1] = F[2] = 0.0;
  fiber_drag(STOKES, RHO, MU, D, LSEG, LF, zero, t, F, &stiff);
  CHECK(len3(F) == 0.0 && stiff > 0.0);
}

void test_paper()
{
  // seed eq. 28-29 with theta from the rod axis; normal law sin-based, tangential cos-based
  auto cdn = [](double Re, double th) {
    return 0.811 * std::pow(std::sin(th), 1.395) + 10.593 * std::pow(Re, -0.847) * std::pow(std::sin(th), 0.895);
  };
  auto cdt = [](double Re, double th) {
    return 0.9 * std::pow(Re, -0.316) * std::pow(std::cos(th), 1.355) + 0.078 * std::pow(std::sin(2 * th), 1.12);
  };
  // known values: cross flow at Re = 1: C_Dn = 0.811 + 10.593 = 11.404 (a cylinder: about 11);
  // axial flow: C_Dt = 0.9 Re^-0.316, no normal drag
  CHECK_REL(paper_cdn(1.0, PI / 2), 11.404, 1e-12);
  CHECK_REL(paper_cdt(10.0, 0.0), 0.9 * std::pow(10.0, -0.316), 1e-12);
  CHECK(paper_cdn(10.0, 0.0) == 0.0);
  CHECK_ABS(paper_cdt(1.0, PI / 2), 0.0, 1e-12);
  double t[3], v[3], F[3], vn[3], vt[3];
  for (int rep = 0; rep < 40; rep++) {
    unit(t);
    const double th = uniform(0.01, PI / 2 - 0.01), Re = std::pow(10.0, uniform(-3.0, 5.0));
    const double V = Re * MU / (RHO * D);
    // flow from either side of the rod: theta in [0, pi/2] is the acute angle
    at_angle(t, rep % 2 ? th : PI - th, V, v);
    split(v, t, vn, vt);
    F[0] = F[1] = F[2] = 0.0;
    CHECK_REL(fiber_drag(PAPER, RHO, MU, D, LSEG, LF, v, t, F), Re, 1e-12);
    // eq. 26-27: F_{n,t} = 1/2 rho C_{Dn,t} D l |V| V_{n,t}
    for (int d = 0; d < 3; d++)
      CHECK_CLOSE(F[d], 0.5 * RHO * D * LSEG * V * (cdn(Re, th) * vn[d] + cdt(Re, th) * vt[d]), 1e-9,
                  0.5 * RHO * D * LSEG * V * V * (cdn(Re, th) + cdt(Re, th)));
  }
}

void test_cotton_sphere()
{
  // cotton: 10.35 Re^-0.825 below Re = 0.8, 10.8 Re^-0.876 above
  CHECK_REL(cotton_cd(0.5), 10.35 * std::pow(0.5, -0.825), 1e-14);
  CHECK_REL(cotton_cd(2.0), 10.8 * std::pow(2.0, -0.876), 1e-14);
  double t[3], v[3], F[3], vn[3], vt[3];
  for (int rep = 0; rep < 10; rep++) {
    unit(t);
    const double Re = std::pow(10.0, uniform(-1.5, 0.5)), V = Re * MU / (RHO * D);
    at_angle(t, uniform(0.0, PI), V, v);
    split(v, t, vn, vt);
    F[0] = F[1] = F[2] = 0.0;
    fiber_drag(COTTON, RHO, MU, D, LSEG, LF, v, t, F);
    const double k = 0.5 * RHO * cotton_cd(Re) * D * LSEG * V;
    for (int d = 0; d < 3; d++) CHECK_CLOSE(F[d], k * vn[d] + 0.5 * k * vt[d], 1e-12, k * V);
  }
  // sphere: F = 3 pi mu D V (1 + 0.15 Re^0.687) below Re = 1000 (= 1/2 rho C_D A V^2 with
  // C_D = 24/Re (1 + 0.15 Re^0.687)), C_D = 0.44 above; the Stokes limit 3 pi mu D V
  for (double Re : {1e-6, 0.1, 1.0, 30.0, 500.0, 2000.0, 1e5}) {
    unit(v);
    const double V = Re * MU / (RHO * D);
    scale3(V, v, v);
    F[0] = F[1] = F[2] = 0.0;
    CHECK_REL(sphere_drag(RHO, MU, D, v, F), Re, 1e-12);
    const double cd = Re < 1000.0 ? 24.0 / Re * (1.0 + 0.15 * std::pow(Re, 0.687)) : 0.44;
    const double Fmag = 0.5 * RHO * cd * PI * D * D / 4.0 * V * V;
    CHECK_REL(len3(F), Fmag, 1e-10);
    CHECK_REL(dot3(F, v), len3(F) * V, 1e-12);    // along V_rel
    if (Re < 1e-3) CHECK_REL(len3(F), 3.0 * PI * MU * D * V, 1e-4);    // Stokes, O(Re^0.687)
  }
  // a fiber segment with law SPHERE is the sphere
  unit(t);
  unit(v);
  double F2[3];
  F[0] = F[1] = F[2] = 0.0;
  fiber_drag(SPHERE, RHO, MU, D, LSEG, LF, v, t, F);
  F2[0] = F2[1] = F2[2] = 0.0;
  sphere_drag(RHO, MU, D, v, F2);
  for (int d = 0; d < 3; d++) CHECK(F[d] == F2[d]);
}

void test_stiffness()
{
  // stiff bounds the spectral radius of -dF/dv (the drag's rate of velocity relaxation)
  double t[3], v[3], worst_paper = 0.0;
  for (const DragLaw *lp : {&PAPER, &COTTON, &SPHERE})
    for (int rep = 0; rep < 200; rep++) {
      const DragLaw &law = *lp;
      unit(t);
      const double lo = &law == &COTTON ? -1.5 : -3.0, hi = &law == &COTTON ? 0.5 : 5.0;
      double Re = std::pow(10.0, uniform(lo, hi));
      if (&law == &SPHERE && std::fabs(Re - 1000.0) < 2.0) Re = 990.0;    // the switch
      if (&law == &COTTON && std::fabs(Re - 0.8) < 1e-3) Re = 0.79;
      const double angle = uniform(0.02, PI - 0.02);
      at_angle(t, angle, Re * MU / (RHO * D), v);
      double F[3], stiff;
      force(law, v, t, F, &stiff);
      const double rad = jacobian_radius(law, v, t);
      if (!CHECK(rad <= stiff * (1.0 + 1e-6)))
        std::printf("  law %s Re %.3g: Jacobian radius %.6g > stiffness %.6g\n", law.name, Re,
                    rad, stiff);
      if (&law == &PAPER) {
        double vn[3], vt[3];
        split(v, t, vn, vt);
        // max(k_n, k_t) = 1/2 rho D l |V| max(C_Dn, C_Dt), theta the acute angle to the axis
        const double th = std::min(angle, PI - angle);
        const double k = 0.5 * RHO * D * LSEG * len3(v) * std::max(paper_cdn(Re, th), paper_cdt(Re, th));
        worst_paper = std::max(worst_paper, rad / k);
      }
      // sphere: exact, the radius is k (1 + slope) along V_rel
      if (&law == &SPHERE) CHECK_REL(rad, stiff, 1e-6);
    }
  // the paper law's measured factor 2.30 (fluid_drag.h) stays under the bound's 2.5
  std::printf("paper law: largest Jacobian radius / max(k_n, k_t) = %.3f (bound %.2f)\n", worst_paper,
              PAPER_STIFFNESS_FACTOR);
  CHECK(worst_paper > 1.0 && worst_paper <= PAPER_STIFFNESS_FACTOR);
}

void test_torque()
{
  double W[3], M[3];
  for (int rep = 0; rep < 10; rep++) {
    unit(W);
    scale3(std::pow(10.0, uniform(0.0, 5.0)), W, W);
    const double Wm = len3(W);
    // Stokes: M = pi mu D^3 W; the seed's eq. 30, M = rho/64 C_w D^5 |W| W, C_w = 64 pi / Re_w,
    // Re_w = rho D^2 |W| / mu, is the same
    M[0] = M[1] = M[2] = 0.0;
    rotational_torque(T_STOKES, MU, D, 0.0, W, M);
    const double Rew = RHO * D * D * Wm / MU, Cw = 64.0 * PI / Rew;
    for (int d = 0; d < 3; d++) {
      CHECK_CLOSE(M[d], PI * MU * D * D * D * W[d], 1e-12, PI * MU * D * D * D * Wm);
      CHECK_CLOSE(M[d], RHO / 64.0 * Cw * std::pow(D, 5) * Wm * W[d], 1e-12, PI * MU * D * D * D * Wm);
    }
    CHECK_REL(torque_stiffness(T_STOKES, MU, D, 0.0), PI * MU * D * D * D, 1e-14);
    // Lukerchenko: the finite-Re factor 1 + 0.0044 Re_p^(1/2)
    const double Re = uniform(0.0, 400.0);
    M[0] = M[1] = M[2] = 0.0;
    rotational_torque(T_LUKERCHENKO, MU, D, Re, W, M);
    for (int d = 0; d < 3; d++)
      CHECK_CLOSE(M[d], PI * MU * D * D * D * (1.0 + 0.0044 * std::sqrt(Re)) * W[d], 1e-12,
                  PI * MU * D * D * D * Wm);
    // stiffness = dM/dW by central differences
    for (const TorqueLaw *law : {&T_STOKES, &T_LUKERCHENKO})
      for (int c = 0; c < 3; c++) {
        double Wp[3], Wn[3], Mp[3], Mn[3];
        copy3(W, Wp), copy3(W, Wn);
        Wp[c] += 1e-6 * Wm, Wn[c] -= 1e-6 * Wm;
        Mp[0] = Mp[1] = Mp[2] = 0.0;
        rotational_torque(*law, MU, D, Re, Wp, Mp);
        Mn[0] = Mn[1] = Mn[2] = 0.0;
        rotational_torque(*law, MU, D, Re, Wn, Mn);
        const double k = torque_stiffness(*law, MU, D, Re);
        for (int r = 0; r < 3; r++)
          CHECK_ABS((Mp[r] - Mn[r]) / (2e-6 * Wm), r == c ? k : 0.0, 1e-8 * k);
      }
    M[0] = M[1] = M[2] = 0.0;
    rotational_torque(T_NONE, MU, D, Re, W, M);
    CHECK(len3(M) == 0.0 && torque_stiffness(T_NONE, MU, D, Re) == 0.0);
  }
}

// the output convention of the core: every law adds its load to the caller's array
void test_laws_add()
{
  double t[3], v[3];
  unit(t);
  at_angle(t, 1.0, 0.5, v);
  for (const DragLaw &law : drag_laws().entries()) {
    double F1[3] = {0, 0, 0}, F2[3] = {1e-3, -2e-3, 3e-3};
    const double base[3] = {F2[0], F2[1], F2[2]};
    law.force(RHO, MU, D, LSEG, LF, v, t, F1, nullptr);
    law.force(RHO, MU, D, LSEG, LF, v, t, F2, nullptr);
    CHECK(len3(F1) > 0.0);
    for (int d = 0; d < 3; d++) CHECK(F2[d] == base[d] + F1[d]);
  }
  const double W[3] = {3.0, -1.0, 2.0};
  double M1[3] = {0, 0, 0}, M2[3] = {1e-9, 2e-9, -3e-9};
  const double base[3] = {M2[0], M2[1], M2[2]};
  rotational_torque(T_LUKERCHENKO, MU, D, 20.0, W, M1);
  rotational_torque(T_LUKERCHENKO, MU, D, 20.0, W, M2);
  for (int d = 0; d < 3; d++) CHECK(M2[d] == base[d] + M1[d]);
}

}    // namespace

int main()
{
  test_laws_add();
  test_stokes();
  test_paper();
  test_cotton_sphere();
  test_stiffness();
  test_torque();
  return vf_test::finish("test_fluid_drag");
}
