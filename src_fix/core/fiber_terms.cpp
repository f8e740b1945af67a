#include "fiber_terms.h"

namespace vf {

void bead_terms(const FiberMaterial &m, const BeadRest &r, double diameter, const RodState &si,
                const RodState *sh, const RodState *sj, double *fi, double *fh, double *fj,
                double energy[4])
{
  if (sj) {
    const double ka = m.scale_axial * axial_stiffness(m.E, r.dnext, r.lnext);
    energy[0] += rod_axial(si, *sj, r.lnext, ka, m.tau, fi, fj);
    const double kt = m.scale_torsion * torsion_stiffness(m.G, r.dnext, r.lnext);
    energy[2] += rod_torsion(si, *sj, r.phi0, kt, m.tau, fi, fj, fi + 3, fj + 3);
  }
  if (sh && sj) {
    const double kb = m.scale_bending * bending_stiffness(m.E, diameter, r.lprev, r.lnext);
    energy[1] += bend_triplet(*sh, si, *sj, r.lprev, r.lnext, r.d0, kb, m.tau, fh, fi, fj, fi + 3);
  }
  // the bead's axis on its tangent: the chord of its neighbours, its rod at a fiber end
  const int nrods = (sh != nullptr) + (sj != nullptr);
  const double mean_rod = (r.lprev + r.lnext) / nrods;
  const double kal = m.scale_torsion * alignment_stiffness(m.E, diameter, mean_rod);
  energy[3] += bead_alignment(si, sh ? *sh : si, sj ? *sj : si, kal, sh ? fh : fi, sj ? fj : fi,
                              fi + 3);
}

}    // namespace vf
