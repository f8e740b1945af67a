// Rest state of bead-rod fibers (seed: "the initial state of the fiber's geometry at time 0"),
// engine-neutral. From the beads of one or more whole fibers (atom ID, unwrapped position,
// orientation, radius) and their bonds: the chain order of every fiber, from its end with the
// lower atom ID, and per bead the rest rod lengths and diameters, the rest bending offset in
// the bead's body frame and the rest twist of its next rod, with material normals that start
// as the z axis projected normal to a fiber's first tangent and are parallel-transported along
// it. The result of a bead depends only on its own fiber, so any grouping of whole fibers gives
// the same rows, bit for bit.
#ifndef VF_REST_STATE_H
#define VF_REST_STATE_H

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace vf {

struct RestBead {
  int64_t tag;       // atom ID (> 0)
  double x[3];       // unwrapped position
  double quat[4];    // orientation (w x y z), body -> space
  double radius;
};

struct RestRow {          // zeros on the side of a fiber end
  int64_t prev, next;     // neighbour atom IDs along the fiber (0: none)
  double lprev, lnext;    // rest rod lengths
  double dprev, dnext;    // rest rod diameters (sum of the two radii)
  double d0[3];           // rest bending offset, body frame (interior beads; rest geometry)
  double phi0;            // rest twist of the rod to next (rest geometry)
  double e3[3], eta[3];   // rest axis and material normal, body frame
};

// what makes a set of beads and bonds no valid fibers (checked in this order)
enum class RestError { NONE, ZERO_RADIUS, NO_BOND, BRANCH, RING, ZERO_ROD, FOLD };

struct RestFailure {
  RestError code = RestError::NONE;
  int64_t bead = 0;         // the bead (first bead of a zero rod)
  int64_t a = 0, b = 0;     // its partner (zero rod), neighbours (fold), neighbour count (branch)
};

// the difference vector of two positions reduced as the engine wants (periodic minimum image);
// empty: left as is
using MinimumImage = std::function<void(double d[3])>;

// the fibers ordered, with tangents and transported normals (space frame); input indices
struct FiberChains {
  std::vector<int> prev, next;            // neighbour indices (-1: none)
  std::vector<double> tangent, normal;    // 3 per bead
  int nchains = 0;
  double rodmax = 0.0, rodmin = 0.0;      // longest, shortest rod (rodmin HUGE_VAL if none)
  RestFailure failure;                    // first problem found (the rest is then undefined)
  std::size_t bytes = 0;                  // peak working memory of the ordering
};

// bonds: pairs of atom IDs (2 per bond, any order, duplicates allowed); bonds to atoms not
// among the beads are ignored. The checks come in the order of RestError, beads in increasing
// atom ID, fibers from the one with the lowest end ID.
FiberChains order_fibers(const std::vector<RestBead> &beads, const std::vector<int64_t> &bonds,
                         const MinimumImage &min_image);

// the rest row of bead b (index into beads) of ordered fibers; straight: no bending offsets and
// rest twists (a straight untwisted rest state)
RestRow rest_row(const std::vector<RestBead> &beads, const FiberChains &chains, int b,
                 bool straight, const MinimumImage &min_image);

// the failure in words, for "Fix beadrod <text>"; group: the name of the beads' group
std::string rest_error_text(const RestFailure &f, const std::string &group);

/* ----------------------------------------------------------------------
   Topology changes. A rod between beads a < b is held by both beads (their rows) and by a
   bond of the engine; what is left of the three says what became of it.
------------------------------------------------------------------------- */

enum LinkHolder { ROD_A = 1, ROD_B = 2, BOND = 4 };    // the rod in a's row, in b's row, a bond
enum class LinkFate { INTACT, NEW_BOND, BOND_DELETED, A_GONE, B_GONE };

// the fate of a pair from the OR of its holders (a bead that is gone holds nothing)
LinkFate link_fate(int holders);

// Removes the rod on one side (next: the rod to next, else to prev) of a bead's row. A bead
// that had two rods becomes a fiber end: its bending offset goes, and its rest axis turns from
// the rest chord onto its remaining rest rod, with the material normal parallel-transported
// along (the remaining rod's rest twist is unchanged: transport from the chord onto the rod and
// then onto itself is the direct transport). A bead that loses its only rod leaves the fibers
// (a zero row).
void cut_rod(RestRow &row, bool next);

}    // namespace vf

#endif
