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
// 0 if unknown). Returns "" or what is wrong, for the fix's error.
std::string fiber_length_for(const DragLaw &law, double length_user, long long molecule,
                             const std::vector<double> &lengths, double D, long long id,
                             double &Lf);

// The explicit drag update overshoots for dt > tau and is unstable above 2 tau
// (docs/fix_cfd_drag.md, "Time step"): "" or the error for a bead of that ID, mass and D.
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
           double id, double step);
  // the keys of a MAXLOC reduction over the ranks: the rank with the worst bead above (0) and
  // below (1) the range; a key of -1 (above) or -INFINITY (below) means none
  void range_keys(double key[2]) const;
  void range_checked() { hi[0] = lo[0] = 0.0; }
};
// the warning for the worst bead info (hi or lo of the rank holding it) on that side
std::string range_warning(const double info[4], bool above);

}    // namespace vf

#endif
