/* -*- c++ -*- ----------------------------------------------------------
   vortexfiber: the plain-MPI collectives of the fix cfd/drag adapters (LAMMPS and LIGGGHTS):
   the global vector's reduction and the worst bead out of a drag law's range over the ranks.
   Header only: each adapter compiles it against its engine's MPI.
------------------------------------------------------------------------- */

#ifndef VF_MPI_FLUID_H
#define VF_MPI_FLUID_H

#include "bead_fluid.h"

#include <cmath>
#include <mpi.h>

namespace vf_mpi {

// the fix's global vector: sums of force and torque (0-5), largest Re_p (6), least relaxation
// time (7) over the ranks
inline void fluid_totals(MPI_Comm world, const vf::FluidTally &t, double all[8])
{
  MPI_Allreduce(t.total, all, 6, MPI_DOUBLE, MPI_SUM, world);
  MPI_Allreduce(&t.total[6], &all[6], 1, MPI_DOUBLE, MPI_MAX, world);
  MPI_Allreduce(&t.total[7], &all[7], 1, MPI_DOUBLE, MPI_MIN, world);
}

// The worst bead above (side 0) and below (1) the range since the last check, for the sides in
// want (the same on every rank): found[side], and its record (vf::FluidTally::hi / lo of the
// rank holding it) in info[side] on every rank.
inline void worst_out_of_range(MPI_Comm world, const vf::FluidTally &t, const bool want[2],
                               bool found[2], double info[2][4])
{
  int me;
  MPI_Comm_rank(world, &me);
  double key[2];
  t.range_keys(key);
  struct { double v; int rank; } mine[2] = {{key[0], me}, {key[1], me}}, all[2];
  MPI_Allreduce(mine, all, 2, MPI_DOUBLE_INT, MPI_MAXLOC, world);
  found[0] = want[0] && all[0].v > 0.0;
  found[1] = want[1] && all[1].v > -INFINITY;
  for (int side = 0; side < 2; side++) {
    if (!found[side]) continue;
    for (int k = 0; k < 4; k++) info[side][k] = side == 0 ? t.hi[k] : t.lo[k];
    MPI_Bcast(info[side], 4, MPI_DOUBLE, all[side].rank, world);
  }
}

}    // namespace vf_mpi

#endif
