// The elastic loads that one bead of a fiber computes, engine-neutral (fix beadrod on every
// engine): the rod to its next bead (axial, torsion), its bending triplet and its alignment
// spring, with the stiffnesses of beadrod.h. Each term is computed by one bead only, so a fiber's
// loads are the sum of these over its beads.
#ifndef VF_FIBER_TERMS_H
#define VF_FIBER_TERMS_H

#include "beadrod.h"

namespace vf {

struct FiberMaterial {
  double E, G;      // Young's and shear modulus
  double tau;       // Kelvin-Voigt retardation time
  double scale_axial, scale_bending, scale_torsion;    // stiffness factors (1: none)
};

struct BeadRest {         // a bead's rest state
  double lprev, lnext;    // rest rod lengths (0 on the side of a fiber end)
  double dnext;           // rest diameter of the rod to next
  double phi0;            // rest twist of the rod to next
  const double *d0;       // rest bending offset, body frame
};

// Adds the loads of bead i's terms: 6 values each (force, torque) to fi, to fh of its previous
// and fj of its next bead (sh, sj null and fh, fj unused where it has none), and the energies
// (axial, bending, torsion, alignment) to energy. diameter: the bead's own (2 r).
void bead_terms(const FiberMaterial &m, const BeadRest &r, double diameter, const RodState &si,
                const RodState *sh, const RodState *sj, double *fi, double *fh, double *fj,
                double energy[4]);

}    // namespace vf

#endif
