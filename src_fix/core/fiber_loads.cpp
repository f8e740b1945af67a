// The loads of the fibers on an engine's beads (fiber_loads.h)
#include "fiber_loads.h"

#include "beadrod.h"
#include "rest_exchange.h"

namespace vf {

void reset_loads(const FiberArrays &a, int nall)
{
  for (int i = 0; i < nall; i++) {
    for (int k = 0; k < LOAD_VALUES; k++) a.load[i][k] = 0.0;
    material_frame(a.quat[i], &a.rows[i][REST_E3X], &a.rows[i][REST_ETAX], a.frame[i],
                   a.frame[i] + 3);
  }
}

void bead_loads(const FiberMaterial &m, const FiberArrays &a, int i, int h, int j,
                double energy[4])
{
  auto state = [&](int k) {
    return RodState{a.x[k], a.v[k], a.omega[k], a.quat[k], a.frame[k], a.frame[k] + 3};
  };
  const double *row = a.rows[i];
  const RodState si = state(i);
  RodState sh{}, sj{};
  if (h >= 0) sh = state(h);
  if (j >= 0) sj = state(j);
  const BeadRest rest{row[REST_LPREV], row[REST_LNEXT], row[REST_DNEXT], row[REST_PHI0],
                      &row[REST_D0X]};
  bead_terms(m, rest, 2.0 * a.radius[i], si, h >= 0 ? &sh : nullptr, j >= 0 ? &sj : nullptr,
             &a.load[i][SLOT_VALUES * SLOT_SELF],
             h >= 0 ? &a.load[h][SLOT_VALUES * SLOT_FROM_NEXT] : nullptr,
             j >= 0 ? &a.load[j][SLOT_VALUES * SLOT_FROM_PREV] : nullptr, energy);
}

void probe_loads(double *const *slots, const std::vector<int> &dofs, double *load)
{
  for (std::size_t a = 0; a < dofs.size(); a++) slot_sum(slots[dofs[a]], load + 6 * a);
}

}    // namespace vf
