// The fluid loads on one bead from the gas it sees (fix cfd/drag on every engine),
// engine-neutral: the gas state at the bead (field, still gas outside it) and the drag force,
// rotational torque and relaxation times of the bead (fluid_drag.h).
#ifndef VF_BEAD_FLUID_H
#define VF_BEAD_FLUID_H

#include "field_grid.h"
#include "fluid_drag.h"

namespace vf {

// what a bead outside the fluid (outside the grid, or in a masked cell) gets
enum class Outside { ERROR, STILL, FREE };

enum class GasAt { FLUID, ERROR, FREE, STILL };
// The gas at x: FLUID (s sampled there), or, outside the fluid, ERROR or FREE (s undefined) or
// STILL (u = 0, Omega = 0, density and viscosity at the nearest point of the grid box).
// inside: x lies in the grid box.
GasAt gas_at(const FieldGrid &grid, const double x[3], Outside outside, FieldSample &s,
             bool &inside);

struct BeadFluidLoad {
  double F[3];      // drag force
  double M[3];      // rotational drag torque (zero when the torque law does not act)
  double Re;        // bead Reynolds number
  double tau_t;     // translational drag relaxation time m / stiffness (INFINITY: none)
  double tau_r;     // rotational drag relaxation time (INFINITY: none)
};

// The loads on a bead of mass m and radius r at relative gas velocity vrel and relative gas
// spin W = Omega - omega. fiber: the law with the bead's unit tangent t, carried length l and
// fiber length Lf; null: the sphere drag.
void bead_fluid_load(const DragLaw *fiber, const TorqueLaw &torque, double rho, double mu,
                     double m, double r, const double vrel[3], const double W[3],
                     const double *t, double l, double Lf, BeadFluidLoad &out);

}    // namespace vf

#endif
