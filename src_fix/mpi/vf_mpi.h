/* -*- c++ -*- ----------------------------------------------------------
   vortexfiber: the plain-MPI collectives of the fix beadrod adapters (LAMMPS and LIGGGHTS run
   on plain MPI communicators): gathers and the reductions of the core's per-rank facts
   (fiber_topology.h). Header only: each adapter compiles it against its engine's MPI.
------------------------------------------------------------------------- */

#ifndef VF_MPI_H
#define VF_MPI_H

#include "fiber_topology.h"
#include "rest_state.h"

#include <climits>
#include <functional>
#include <mpi.h>
#include <vector>

namespace vf_mpi {

// the concatenation of every rank's values in rank order on every rank; offset: where this
// rank's values start
template <class T>
std::vector<T> allgather(MPI_Comm world, const std::vector<T> &in, int *offset = nullptr)
{
  int me, np;
  MPI_Comm_rank(world, &me);
  MPI_Comm_size(world, &np);
  MPI_Datatype item;
  MPI_Type_contiguous((int) sizeof(T), MPI_BYTE, &item);
  MPI_Type_commit(&item);
  int n = (int) in.size();
  std::vector<int> counts(np), displs(np, 0);
  MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, world);
  for (int p = 1; p < np; p++) displs[p] = displs[p - 1] + counts[p - 1];
  std::vector<T> out(displs.back() + counts.back());
  MPI_Allgatherv(const_cast<T *>(in.data()), n, item, out.data(), counts.data(), displs.data(),
                 item, world);
  MPI_Type_free(&item);
  if (offset) *offset = displs[me];
  return out;
}

// the fact of the rank with the smallest key on every rank; whether any rank had one
inline bool first_over_ranks(MPI_Comm world, vf::RankFact &fact)
{
  struct {
    double key;
    int rank;
  } in{fact.key, 0}, out{};
  MPI_Comm_rank(world, &in.rank);
  MPI_Allreduce(&in, &out, 1, MPI_DOUBLE_INT, MPI_MINLOC, world);
  if (out.key == HUGE_VAL) return false;
  MPI_Bcast(fact.v, 4, MPI_LONG_LONG, out.rank, world);
  fact.key = out.key;
  return true;
}

// the first rest-state failure over the ranks (by RestError, then atom ID); code NONE: none
inline vf::RestFailure first_failure(MPI_Comm world, const vf::RestFailure &f)
{
  int code = vf::failure_code(f), first = 0;
  MPI_Allreduce(&code, &first, 1, MPI_INT, MPI_MIN, world);
  if (first == INT_MAX) return vf::RestFailure{};
  vf::RankFact fact = vf::failure_fact(f, first);
  first_over_ranks(world, fact);
  return vf::failure_of(fact);
}

// sums over the ranks in place, and the largest over the ranks (a stiffness probe's reductions)
inline std::function<void(double *, int)> sum_in_place(MPI_Comm world)
{
  return [world](double *v, int n) {
    const std::vector<double> in(v, v + n);
    MPI_Allreduce(const_cast<double *>(in.data()), v, n, MPI_DOUBLE, MPI_SUM, world);
  };
}
inline std::function<double(double)> largest(MPI_Comm world)
{
  return [world](double v) {
    double out = 0.0;
    MPI_Allreduce(&v, &out, 1, MPI_DOUBLE, MPI_MAX, world);
    return out;
  };
}

}    // namespace vf_mpi

#endif
