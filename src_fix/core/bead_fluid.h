// The fluid loads on one bead from the gas it sees (fix cfd/drag on every engine),
// engine-neutral: the gas state at the bead (field, still gas outside it) and the drag force,
// rotational torque and relaxation times of the bead (fluid_drag.h).
#ifndef VF_BEAD_FLUID_H
#define VF_BEAD_FLUID_H

#include "field_grid.h"
#include "fluid_drag.h"

#include <string>
#include <vector>

namespace vf {

// what a bead outside the fluid (outside the grid, or in a masked cell) gets
enum class Outside { ERROR, STILL, FREE };

enum class GasAt { FLUID, ERROR, FREE, STILL };
// The gas at x: FLUID (s sampled there), or, outside the fluid, ERROR or FREE (s undefined) or
// STILL (u = 0, Omega = 0, density and viscosity at the nearest point of the grid box).
// inside: x lies in the grid box.
GasAt gas_at(const FieldGrid &grid, const double x[3], Outside outside, FieldSample &s,
             bool &inside);

// what the loads of a bead tell the fix besides the force and torque
struct BeadFluidRates {
  double Re;        // bead Reynolds number
  double tau_t;     // translational drag relaxation time m / stiffness (INFINITY: none)
  double tau_r;     // rotational drag relaxation time (INFINITY: none)
};

// The loads on a bead of mass m and radius r at relative gas velocity vrel and relative gas
// spin W = Omega - omega: adds the drag force to F and the rotational drag torque to M (nothing
// when the torque law does not act). fiber: the law with the bead's unit tangent t, carried
// length l and fiber length Lf; null: the sphere drag.
BeadFluidRates bead_fluid_load(const DragLaw *fiber, const TorqueLaw &torque, double rho,
                               double mu, double m, double r, const double vrel[3],
                               const double W[3], const double *t, double l, double Lf,
                               double F[3], double M[3]);

// The fiber length L_f of the slender-body logarithm for a bead of fiber `molecule` carrying a
// rod: the user's (length_user > 0), else its fiber's when the run started (lengths[molecule],
// 0 if unknown). False when it is unknown, or too short for a slender law (ln(L_f / D) -/+ 1/2
// must stay positive: L_f > 2 D); fiber_length_error says why, for the fix's error.
inline bool fiber_length_ok(const DragLaw &law, double length_user, long long molecule,
                            const std::vector<double> &lengths, double D, double &Lf)
{
  Lf = length_user;
  if (Lf <= 0.0)
    Lf = (molecule >= 0 && molecule < (long long) lengths.size()) ? lengths[molecule] : 0.0;
  return Lf > 0.0 && !(law.slender && Lf <= 2.0 * D);
}
std::string fiber_length_error(const DragLaw &law, double length_user, long long molecule,
                               const std::vector<double> &lengths, double D, long long id);

// The explicit drag update overshoots for dt > tau and is unstable above 2 tau
// (docs/fix_cfd_drag.md, "Time step"): false for dt > tau; drag_step_error is the error for a
// bead of that ID, mass and D.
inline bool drag_step_ok(double dt, const BeadFluidRates &r)
{
  return !(dt > (r.tau_t < r.tau_r ? r.tau_t : r.tau_r));
}
std::string drag_step_error(double dt, const BeadFluidRates &r, long long id, double m, double D,
                            long long step);

// fix cfd/drag's global vector over one rank's beads in a step, and the beads whose Re_p left
// the stated range of the law applied to them since the last range check
struct FluidTally {
  double total[8];       // sum of F (0-2), of M (3-5), largest Re_p (6), least relaxation time (7)
  double hi[4], lo[4];   // Re_p, bead ID, law index, step of the largest Re_p above the range /
                         // smallest below it (Re_p 0: none)
  FluidTally();
  void start_step();     // the totals of a new step
  void add(const DragLaw &used, const double F[3], const double M[3], const BeadFluidRates &r,
           double id, double step)
  {
    for (int d = 0; d < 3; d++) total[d] += F[d];
    for (int d = 0; d < 3; d++) total[3 + d] += M[d];
    if (r.Re > total[6]) total[6] = r.Re;
    const double tau = r.tau_t < r.tau_r ? r.tau_t : r.tau_r;
    if (tau < total[7]) total[7] = tau;
    if (r.Re > used.re_hi && r.Re > hi[0]) {
      hi[0] = r.Re; hi[1] = id; hi[2] = (double) drag_laws().index(used); hi[3] = step;
    }
    if (r.Re > 0.0 && r.Re < used.re_lo && (lo[0] == 0.0 || r.Re < lo[0])) {
      lo[0] = r.Re; lo[1] = id; lo[2] = (double) drag_laws().index(used); lo[3] = step;
    }
  }
  // the keys of a MAXLOC reduction over the ranks: the rank with the worst bead above (0) and
  // below (1) the range; a key of -1 (above) or -INFINITY (below) means none
  void range_keys(double key[2]) const;
  void range_checked() { hi[0] = lo[0] = 0.0; }
};
// the warning for the worst bead info (hi or lo of the rank holding it) on that side
std::string range_warning(const double info[4], bool above);

}    // namespace vf

#endif
