#include "bead_fluid.h"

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

void bead_fluid_load(const DragLaw *fiber, const TorqueLaw &torque, double rho, double mu,
                     double m, double r, const double vrel[3], const double W[3],
                     const double *t, double l, double Lf, BeadFluidLoad &out)
{
  const double D = 2.0 * r;
  double stiff = 0.0;
  if (fiber) out.Re = fiber->force(rho, mu, D, l, Lf, vrel, t, out.F, &stiff);
  else out.Re = sphere_drag(rho, mu, D, vrel, out.F, &stiff);
  out.tau_t = stiff > 0.0 ? m / stiff : INFINITY;
  const double krot = torque.stiffness(mu, D, out.Re);
  out.tau_r = krot > 0.0 ? 0.4 * m * r * r / krot : INFINITY;
  // the torque (seed eq. 30) is linear in W: M = krot W, the rotational_torque of this krot
  out.M[0] = out.M[1] = out.M[2] = 0.0;
  if (torque.acts) scale3(krot, W, out.M);
}

}    // namespace vf
