// fix wall/mesh's reductions over the ranks, the same on every engine; header-only, compiled
// against each engine's MPI (the core has no MPI)
#ifndef VF_MPI_WALL_H
#define VF_MPI_WALL_H

#include "wall_pass.h"

#include <algorithm>
#include <mpi.h>
#include <string>

namespace vf_mpi {

// a start check's first bad bead (rod) over all ranks: false if none; else its ID and the n
// values of the rank that found it (vf::StartBad)
inline bool first_bad(MPI_Comm world, const vf::StartBad &bad, int n, double &tag, double *all)
{
  MPI_Allreduce(&bad.tag, &tag, 1, MPI_DOUBLE, MPI_MIN, world);
  if (tag == 1e300) return false;
  double mine[6] = {0, 0, 0, 0, 0, 0};
  if (bad.tag == tag) std::copy(bad.info, bad.info + n, mine);
  MPI_Allreduce(mine, all, n, MPI_DOUBLE, MPI_SUM, world);
  return true;
}

// the message of the first rank that has one (msg: this rank's, "" if none), on every rank;
// false if no rank has one
inline bool first_message(MPI_Comm world, int me, int nprocs, std::string &msg)
{
  if (nprocs == 1) return !msg.empty();
  const int mine = msg.empty() ? nprocs : me;
  int first;
  MPI_Allreduce(&mine, &first, 1, MPI_INT, MPI_MIN, world);
  if (first == nprocs) return false;
  int len = (int) msg.size();
  MPI_Bcast(&len, 1, MPI_INT, first, world);
  msg.resize(len);
  MPI_Bcast(&msg[0], len, MPI_CHAR, first, world);
  return true;
}

// the integer maximum over the ranks (one rank: n)
inline int max_all(MPI_Comm world, int nprocs, int n)
{
  int all = n;
  if (nprocs > 1) MPI_Allreduce(&n, &all, 1, MPI_INT, MPI_MAX, world);
  return all;
}

}    // namespace vf_mpi

#endif
