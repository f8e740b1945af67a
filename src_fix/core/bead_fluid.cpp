#include "bead_fluid.h"

#include "text.h"
#include "vec3.h"

#include <algorithm>
#include <cmath>

namespace vf {

GasAt gas_at(const FieldGrid &grid, const double x[3], Outside outside, FieldSample &s,
             bool &inside)
{
  inside = grid.sample(x, s);
  if (inside && s.mask >= 0.5) return GasAt::FLUID;
  if (outside == Outside::ERROR) return GasAt::ERROR;
  if (outside == Outside::FREE) return GasAt::FREE;
  double lo[3], hi[3], xc[3];
  grid.bounds(lo, hi);
  for (int d = 0; d < 3; d++) xc[d] = std::min(hi[d], std::max(lo[d], x[d]));
  FieldSample c;
  grid.sample(xc, c);
  s = c;
  for (int d = 0; d < 3; d++) s.u[d] = s.omega[d] = 0.0;
  return GasAt::STILL;
}

BeadFluidRates bead_fluid_load(const DragLaw *fiber, const TorqueLaw &torque, double rho,
                               double mu, double m, double r, const double vrel[3],
                               const double W[3], const double *t, double l, double Lf,
                               double F[3], double M[3])
{
  const double D = 2.0 * r;
  double stiff = 0.0;
  BeadFluidRates out;
  if (fiber) out.Re = fiber->force(rho, mu, D, l, Lf, vrel, t, F, &stiff);
  else out.Re = sphere_drag(rho, mu, D, vrel, F, &stiff);
  out.tau_t = stiff > 0.0 ? m / stiff : INFINITY;
  const double krot = torque.stiffness(mu, D, out.Re);
  out.tau_r = krot > 0.0 ? 0.4 * m * r * r / krot : INFINITY;
  // the torque (seed eq. 30) is linear in W: M = krot W, the rotational_torque of this krot
  if (torque.acts)
    for (int d = 0; d < 3; d++) M[d] += krot * W[d];
  return out;
}

std::string fiber_length_error(const DragLaw &law, double length_user, long long molecule,
                               const std::vector<double> &lengths, double D, long long id)
{
  double Lf;
  if (fiber_length_ok(law, length_user, molecule, lengths, D, Lf)) return "";
  if (Lf <= 0.0)
    return format("Fix cfd/drag: bead %lld carries a rod but its fiber (molecule %lld) had no "
                  "length when the run started: a fiber whose beads changed molecule ID "
                  "during the run; give keyword length", id, molecule);
  return format("Fix cfd/drag drag %s needs a fiber length L_f > 2 D: bead %lld has L_f = %g m, "
                "D = %g m (check keyword length)", law.name, id, Lf, D);
}

std::string drag_step_error(double dt, const BeadFluidRates &r, long long id, double m, double D,
                            long long step)
{
  if (drag_step_ok(dt, r)) return "";
  const double tau = std::min(r.tau_t, r.tau_r);
  return format("Fix cfd/drag: time step %.6g s exceeds the %s drag relaxation time %.6g s of "
                "bead %lld (mass %.6g kg, D %.6g m, Re_p %.6g) at step %lld: the explicit drag "
                "update overshoots above it and is unstable above twice it; use timestep <= "
                "%.6g", dt, r.tau_t <= r.tau_r ? "translational" : "rotational", tau, id, m, D,
                r.Re, step, tau);
}

FluidTally::FluidTally()
{
  start_step();
  for (int k = 0; k < 4; k++) hi[k] = lo[k] = 0.0;
}

void FluidTally::start_step()
{
  for (double &t : total) t = 0.0;
  total[7] = INFINITY;
}

void FluidTally::range_keys(double key[2]) const
{
  key[0] = hi[0] > 0.0 ? hi[0] : -1.0;           // largest Re_p above
  key[1] = lo[0] > 0.0 ? -lo[0] : -INFINITY;     // smallest Re_p below
}

std::string range_warning(const double info[4], bool above)
{
  const DragLaw &used = drag_laws().entries()[(size_t) info[2]];
  return format("Fix cfd/drag: bead %lld has Re_p = %.6g at step %lld, %s the range %g <= Re_p "
                "<= %g of drag law %s: the law is extrapolated (warned once)",
                (long long) info[1], info[0], (long long) info[3], above ? "above" : "below",
                used.re_lo, used.re_hi, used.name);
}

}    // namespace vf
