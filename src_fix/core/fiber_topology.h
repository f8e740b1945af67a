// Whether the engine's bonds and molecule IDs still make the fibers, engine-neutral (fix beadrod
// on every engine): the steps of the checks at the rank an exchange sent the beads and bonds
// to, the facts each rank finds (reduced over the ranks by the adapter: the rank with the
// smallest key reports), and the messages. No communication here.
#ifndef VF_FIBER_TOPOLOGY_H
#define VF_FIBER_TOPOLOGY_H

#include "rest_exchange.h"
#include "rest_state.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace vf {

// what one rank found; over the ranks the one with the smallest key counts (HUGE_VAL: none)
struct RankFact {
  double key = HUGE_VAL;
  long long v[4] = {0, 0, 0, 0};
  bool found() const { return key != HUGE_VAL; }
};

// the atom IDs of a bead's bonds that are on (type > 0) and that keep(ID) accepts, into out
template <class Tag, class Keep>
void live_bonds(int nbond, const int *type, const Tag *partner, Keep keep,
                std::vector<int64_t> &out)
{
  out.clear();
  for (int m = 0; m < nbond; m++)
    if (type[m] > 0 && keep(partner[m])) out.push_back((int64_t) partner[m]);
}
template <class Tag>
void live_bonds(int nbond, const int *type, const Tag *partner, std::vector<int64_t> &out)
{
  live_bonds(nbond, type, partner, [](Tag) { return true; }, out);
}

/* ----------------------------------------------------------------------
   Molecule IDs as fibers: every bead has one (> 0) and no bond joins two molecules
------------------------------------------------------------------------- */

// a bead (partner 0) or a bond end, on its way to the rank of its atom ID (tag mod nprocs):
// the bond from bead `partner` of molecule `fiber` ends at tag
struct MoleculeItem {
  int64_t tag, fiber, partner;
};

// the items of a bead of molecule mol with bonds to the atom IDs bonds, and their ranks
void molecule_items(int64_t tag, int64_t mol, const std::vector<int64_t> &bonds, int nprocs,
                    std::vector<MoleculeItem> &items, std::vector<int> &procs);
// the bead with the lowest atom ID among the items that has no molecule ID (<= 0): ID, molecule
RankFact unnamed_bead(const std::vector<MoleculeItem> &items);
// At the rank of the atom IDs: the bond joining two molecules with the lowest first bead (a < b,
// molecule of a, molecule of b). bytes: the working memory.
RankFact molecule_conflict(const MoleculeItem *in, int n, std::size_t &bytes);
// "bead 3 has molecule ID 0", "the bond between beads 4 and 5 joins molecules 1 and 3",
// "molecule 1 holds 4 chains" (v: split fiber, chains)
std::string unnamed_text(const long long v[4]);
std::string conflict_text(const long long v[4]);
std::string split_text(const long long v[4]);

/* ----------------------------------------------------------------------
   Rest state by fiber: items of a bead, the rows back at the owner, failures over the ranks
------------------------------------------------------------------------- */

// a bead (rest_state.h) with its bonds as FiberItems of molecule fiber (rest_exchange.h), owned
// by rank proc: beyond two bonds an item without the bead (proc -1) carries the earlier ones
void fiber_items(const RestBead &b, int64_t fiber, int proc, const std::vector<int64_t> &bonds,
                 std::vector<FiberItem> &items);
// the bead's RestBead
RestBead rest_bead(int64_t tag, const double x[3], const double quat[4], double radius);
// the bonds of a bead as atom-ID pairs (order_fibers)
void bond_pairs(int64_t tag, const std::vector<int64_t> &bonds, std::vector<int64_t> &pairs);

// Gathered: every rank holds the whole group (all, allpairs) and writes the rows of its own
// beads all[offset + b] into rows[local[b]] unless the fibers fail (the same failure on every
// rank). bytes: the step's memory without the rank's own beads and pairs.
FiberChains gathered_rows(const std::vector<RestBead> &all, const std::vector<int64_t> &allpairs,
                          int offset, const std::vector<int> &local, bool straight,
                          const MinimumImage &min_image, double *const *rows, std::size_t &bytes);

// Where the rows (REST_ROW doubles each, atom ID first) go among the beads tags: where[k] is
// the index of row k's bead. Returns the message of a row of a bead not here or of a bead
// without a row ("" if none), for "Fix beadrod <id>: ...".
std::string place_rows(const double *rows, int nrows, const std::vector<int64_t> &tags,
                       const std::string &id, std::vector<int> &where);

// a rest-state failure for the reduction over the ranks: the code to take the smallest of
// (INT_MAX: none), then the fact of the rank whose failure has that code (key: its bead)
int failure_code(const RestFailure &f);
RankFact failure_fact(const RestFailure &f, int first_code);
RestFailure failure_of(const RankFact &fact);

/* ----------------------------------------------------------------------
   Topology changes (rest_state.h: link_fate, cut_rod): the rods and bonds of each pair of
   beads a < b meet at the rank of a
------------------------------------------------------------------------- */

// a rod (seen from its bead a or b) or a bond between beads a < b, on its way to the rank of a
struct LinkItem {
  int64_t a, b;
  int kind;    // ROD_A, ROD_B or BOND
  int proc;    // the rank that holds it
};

// the items of bead tag: its rods (to the neighbours prev, next of its row, 0: none) and its
// bonds within the group, with the ranks they go to; me: this rank
void link_items(int64_t tag, int64_t prev, int64_t next, const std::vector<int64_t> &bonds,
                int me, int nprocs, std::vector<LinkItem> &items, std::vector<int> &procs);

struct LinkCheck {
  std::vector<LinkItem> back;    // the rods to cut, to the ranks that hold them
  std::vector<int> dest;         // those ranks
  int ncut = 0;                  // rods to cut
  RankFact cut;                  // the first (lowest pair): a, b, the bead gone (0: bond deleted)
  RankFact new_bond;             // the first bond without a rod: a, b
};
LinkCheck check_links(const LinkItem *in, int n);

// the rods of a packed row (rest_exchange.h) to bead partner removed (cut_rod)
void cut_rods_to(double *row, int64_t partner);
// beads of the group that start a chain (no previous, a next bead), over packed rows
int fiber_starts(const double *const *rows, const int *mask, int groupbit, int n);

// "the bond of the rod between beads 10 and 11 was deleted" or "bead 7, the rod partner of bead
// 6, is gone (deleted, lost or removed from group <group>)"
std::string cut_text(const long long v[4], const std::string &group);
// the log line of the cut rods (ends with a newline)
std::string cut_report(const std::string &id, int ncut, const std::string &first, int nfibers);
// the message of a new bond (v: its beads)
std::string new_bond_text(const std::string &id, const long long v[4]);

}    // namespace vf

#endif
