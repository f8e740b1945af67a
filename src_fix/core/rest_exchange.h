// Rest state by fiber (rest_state.h), the engine-neutral step of the exchange: the rank that
// got whole fibers (the beads of a molecule and their bonds, as FiberItems from their owners)
// orders each and makes a row per bead, grouped by the rank that owns the bead. No
// communication here: the adapters send the items and the rows (LAMMPS by rendezvous,
// LIGGGHTS by MPI_Alltoallv).
#ifndef VF_REST_EXCHANGE_H
#define VF_REST_EXCHANGE_H

#include "rest_state.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace vf {

// a bead of a fiber with up to two of its bonds; a bead with more bonds sends the others in
// items without a bead (proc -1)
struct FiberItem {
  int64_t fiber;         // molecule ID
  int64_t tag;           // the bead
  int64_t partner[2];    // the other atoms of its bonds
  int nbond;             // how many of partner are set
  int proc;              // the rank that owns the bead; -1: bonds only
  double x[3], quat[4], radius;    // unwrapped position, orientation (w x y z), radius
};

// values of a packed row after the atom ID: prev next lprev lnext dprev dnext d0(3) phi0 e3(3)
// eta(3), the order of the adapters' per-bead state
enum RestField { REST_PREV, REST_NEXT, REST_LPREV, REST_LNEXT, REST_DPREV, REST_DNEXT, REST_D0X,
                 REST_D0Y, REST_D0Z, REST_PHI0, REST_E3X, REST_E3Y, REST_E3Z, REST_ETAX, REST_ETAY,
                 REST_ETAZ, REST_NVAL };
constexpr int REST_ROW = 1 + REST_NVAL;    // doubles per row: atom ID, values

void pack_row(const RestRow &r, double *row);    // REST_NVAL values
RestRow unpack_row(const double *row);

// what fiber_rows found on its fibers
struct FiberRowStats {
  RestFailure failure;         // first failure (by RestError, then bead)
  int64_t split_fiber = 0;     // lowest fiber of more than one chain (0: none)
  int split_chains = 0;        // its chain count
  int nchains = 0;             // fibers ordered
  double rodmax = 0.0, rodmin = 0.0;    // over the ordered fibers (rodmin HUGE_VAL if none)
  std::size_t bytes = 0;       // peak working memory (without the items and rows)
};

// rows per owner rank (0 .. nprocs-1) of the items that carry a bead
std::vector<int> rows_per_owner(const FiberItem *items, int n, int nprocs);

// Orders the fibers of the items (whole fibers, any order) and writes a row (REST_ROW doubles)
// per bead into rows, grouped by owner as rows_per_owner counts them (in each group by fiber).
// The rows of a fiber that fails or holds several chains are zero but for the atom ID.
FiberRowStats fiber_rows(const FiberItem *items, int n, int nprocs, bool straight,
                         const MinimumImage &min_image, double *rows);

}    // namespace vf

#endif
