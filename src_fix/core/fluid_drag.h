// Fluid loads on a bead from the local gas state (seed section 2.1.2, eq. 25-30; the laws and
// their reconstruction are documented in docs/fix_cfd_drag.md).
// Engine-neutral. Output convention of the whole core (as the bead-rod kernels, beadrod.h):
// a force or torque is added to the caller's output array, never written over it; a caller that
// wants the load alone passes a zeroed array. Each kernel adds its complete value once.
#ifndef VF_FLUID_DRAG_H
#define VF_FLUID_DRAG_H

#include "registry.h"

namespace vf {

// A drag law, looked up by name in drag_laws() once (when the fix is defined) and called per
// bead through `force`. Adding a law: docs/extending.md.
struct DragLaw {
  const char *name;
  const char *description;    // one line, for the docs and vortexfiber.styles()
  double re_lo, re_hi;        // stated range lo <= Re_p <= hi (docs/fix_cfd_drag.md, "Validity")
  bool fiber;                 // uses the bead's axis and carried length (false: isotropic sphere)
  bool slender;               // uses ln(L_f / D): needs L_f > 2 D
  // adds the load of fiber_drag below to F (t, l, Lf unused by a law with fiber = false)
  double (*force)(double rho, double mu, double D, double l, double Lf, const double vrel[3],
                  const double t[3], double F[3], double *stiff);
};
// paper, stokes, stokes/rft, cotton, sphere
const Registry<DragLaw> &drag_laws();

// A rotational drag torque law: M = k W with k = stiffness(mu, D, Re_p) (N m s).
struct TorqueLaw {
  const char *name;
  const char *description;
  bool acts;    // false for `no`: the fix adds no torque
  double (*stiffness)(double mu, double D, double Re_p);
};
// no, stokes, lukerchenko
const Registry<TorqueLaw> &torque_laws();

// Bead Reynolds number Re_p = rho D |V_rel| / mu (seed eq. 23, with V_rel of eq. 25)
double bead_reynolds(double rho, double mu, double D, const double vrel[3]);

// Drag coefficients of the `paper` law (seed eq. 28-29, exponent signs reconstructed):
// theta = angle between V_rel and the rod axis in [0, pi/2]; psi = pi/2 - theta is the seed's
// angle of incidence (measured from the rod normal).
double paper_cdn(double Re, double theta);
double paper_cdt(double Re, double theta);
// Both from c = cos(theta) in [0, 1] (what fiber_drag uses: no trigonometric calls)
void paper_coefficients(double Re, double c, double &cdn, double &cdt);
// Measured cotton-fiber correlation C_D(Re) (normal drag; tangential = half of it)
double cotton_cd(double Re);

// Drag force on the fiber length l carried by a bead with unit tangent t (eq. 26-27).
// Lf is the fiber length for the slender-body logarithm (stokes laws only).
// Adds the force to F and returns Re_p.
// stiff (when not null): the drag stiffness, an upper bound of the spectral radius of the
// Jacobian -dF/dv of the force with respect to the bead velocity (N s/m); the drag relaxes a
// velocity perturbation of a bead of mass m with the time constant m / stiff.
inline double fiber_drag(const DragLaw &law, double rho, double mu, double D, double l,
                         double Lf, const double vrel[3], const double t[3], double F[3],
                         double *stiff = nullptr)
{
  return law.force(rho, mu, D, l, Lf, vrel, t, F, stiff);
}

// Isotropic drag of a sphere of diameter D (Schiller-Naumann, C_D = 24/Re (1 + 0.15 Re^0.687)
// for Re < 1000, 0.44 above). Adds the force to F, returns Re_p; stiff as for fiber_drag.
double sphere_drag(double rho, double mu, double D, const double vrel[3], double F[3],
                   double *stiff = nullptr);

// The paper law's Jacobian has a spectral radius of up to 2.30 max(k_n, k_t) (k = |F_n|/|V_n|,
// |F_t|/|V_t|; measured on 1e-3 <= Re_p <= 1e5 over all angles, the angular dependence of
// C_Dn, C_Dt included): the stiffness bound uses this factor with a margin.
constexpr double PAPER_STIFFNESS_FACTOR = 2.5;

// Rotational drag stiffness -dM/domega (N m s) of the torque law (linear in W).
inline double torque_stiffness(const TorqueLaw &law, double mu, double D, double Re_p)
{
  return law.stiffness(mu, D, Re_p);
}

// Rotational drag torque (seed eq. 30, Lukerchenko): M = rho/64 C_w D^5 |W| W with
// W = Omega_f - omega_p. STOKES: C_w = 64 pi / Re_w (M = pi mu D^3 W); LUKERCHENKO: the seed's
// finite-Re factor (1 + 0.0044 Re_p^(1/2)) on top of it. Adds the torque to M.
void rotational_torque(const TorqueLaw &law, double mu, double D, double Re_p, const double W[3],
                       double M[3]);

}    // namespace vf

#endif
