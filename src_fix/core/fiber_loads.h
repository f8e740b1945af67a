// The loads of the fibers on an engine's beads, engine-neutral (fix beadrod on every engine):
// the arrays a force evaluation reads and writes, the loop body that computes one bead's terms
// (fiber_terms.h) into per-bead slots, and the fixed-order sums of the slots. Each bead holds
// one slot (6 values: force, torque) per computing bead, its previous, itself and its next, so
// that after the engine's reverse communication the sum has the same order on any number of
// ranks (docs/fix_beadrod.md).
#ifndef VF_FIBER_LOADS_H
#define VF_FIBER_LOADS_H

#include "fiber_terms.h"
#include "rest_exchange.h"
#include "stability.h"

#include <cstdint>
#include <vector>

namespace vf {

enum { SLOT_FROM_PREV, SLOT_SELF, SLOT_FROM_NEXT, NSLOT };
constexpr int SLOT_VALUES = 6;                      // fx fy fz tx ty tz
constexpr int LOAD_VALUES = NSLOT * SLOT_VALUES;    // per bead

struct FiberArrays {       // per bead (owned and ghost), indexed like the engine's atoms
  double **x, **v, **omega;
  double **quat;           // orientation (w x y z, body -> space)
  double **rows;           // packed rest rows (rest_exchange.h: REST_NVAL values)
  const double *radius;
  double **frame;          // space-frame axis and material normal (6), set by reset_loads
  double **load;           // LOAD_VALUES slots, zeroed by reset_loads
};

// zero the slots of beads 0 .. nall-1 and set their space-frame axes and normals
void reset_loads(const FiberArrays &a, int nall);
// The terms of bead i (fiber_terms.h: bead_terms) with its previous bead h and next bead j
// (local indices, -1: none) into the slots of the three beads; energies added to energy.
void bead_loads(const FiberMaterial &m, const FiberArrays &a, int i, int h, int j,
                double energy[4]);
// the load (6 values) of a bead: its slots summed in the fixed order (prev + self) + next
inline void slot_sum(const double *b, double out[6])
{
  for (int k = 0; k < 6; k++) out[k] = (b[k] + b[SLOT_VALUES + k]) + b[2 * SLOT_VALUES + k];
}
// the summed slots added to the force and torque of the owned beads 0 .. n-1 of the group
inline void add_loads(double *const *load, const int *mask, int groupbit, int n, double **f,
                      double **torque)
{
  for (int i = 0; i < n; i++) {
    if (!(mask[i] & groupbit)) continue;
    double s[6];
    slot_sum(load[i], s);
    for (int k = 0; k < 3; k++) {
      f[i][k] += s[k];
      torque[i][k] += s[3 + k];
    }
  }
}

// The owned beads of the group on a fiber (mask, packed rows, 0 .. n-1) as the beads of a
// stiffness probe (stability.h); returns their local indices.
template <class Tag>
std::vector<int> probe_beads(StiffnessProbe &p, int n, const int *mask, int groupbit,
                             double *const *rows, const Tag *tag, double **x, double **quat,
                             const double *mass, const double *radius)
{
  std::vector<int> dofs;
  for (int i = 0; i < n; i++)
    if ((mask[i] & groupbit) && (rows[i][REST_PREV] != 0.0 || rows[i][REST_NEXT] != 0.0)) {
      dofs.push_back(i);
      p.tag.push_back((int64_t) tag[i]);
      p.x.push_back(x[i]);
      p.quat.push_back(quat[i]);
      p.mass.push_back(mass[i]);
      p.radius.push_back(radius[i]);
    }
  return dofs;
}

// the summed slots of the beads dofs into load (6 per bead), for the probe's evaluate
void probe_loads(double *const *slots, const std::vector<int> &dofs, double *load);

}    // namespace vf

#endif
