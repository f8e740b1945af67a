// Core unit tests of the topology checks of fix beadrod (src_fix/core/fiber_topology.*):
//  - the molecule check on small topologies, through the items every rank makes
//    (molecule_items, fiber_items) and the steps at the receiving rank (molecule_conflict,
//    fiber_rows): a chain, two chains in two molecules, two chains in one molecule (split), a
//    branch, a ring, a bond joining two molecules, a bead without molecule ID (unnamed_bead);
//  - the failure reduction's choice: the smallest code, then the lowest bead (failure_code,
//    failure_fact, failure_of, as an adapter reduces them over "ranks");
//  - the link check: an intact rod, a new bond, a deleted bond, a gone bead (check_links), the
//    cuts applied to packed rows (cut_rods_to), fiber_starts; place_rows; the messages.
#include "check.h"
#include "fiber_topology.h"
#include "rest_exchange.h"

#include <climits>
#include <cmath>
#include <map>
#include <string>
#include <vector>

using namespace vf;

namespace {

struct Topology {
  std::vector<int64_t> tags, mols;
  std::vector<std::pair<int64_t, int64_t>> bonds;    // each bond held by its first bead
};

// the bonds of bead t as its engine holds them (the first bead of each bond)
std::vector<int64_t> bonds_of(const Topology &t, int64_t tag)
{
  std::vector<int64_t> out;
  for (auto [a, b] : t.bonds)
    if (a == tag) out.push_back(b);
  return out;
}

// the molecule check as one rank sees it (np ranks of atom IDs, all items here)
RankFact conflict_of(const Topology &t, int np)
{
  std::vector<MoleculeItem> items;
  std::vector<int> procs;
  for (size_t k = 0; k < t.tags.size(); k++)
    molecule_items(t.tags[k], t.mols[k], bonds_of(t, t.tags[k]), np, items, procs);
  CHECK(procs.size() == items.size());
  for (size_t k = 0; k < items.size(); k++) CHECK(procs[k] == (int) (items[k].tag % np));
  // every destination rank checks its items; the lowest key wins
  RankFact best;
  for (int p = 0; p < np; p++) {
    std::vector<MoleculeItem> mine;
    for (size_t k = 0; k < items.size(); k++)
      if (procs[k] == p) mine.push_back(items[k]);
    size_t bytes = 0;
    const RankFact f = molecule_conflict(mine.data(), (int) mine.size(), bytes);
    if (f.key < best.key) best = f;
  }
  return best;
}

// the by-fiber rows of the topology on one rank: the stats of fiber_rows
FiberRowStats rows_of(const Topology &t)
{
  std::vector<FiberItem> items;
  for (size_t k = 0; k < t.tags.size(); k++) {
    const double x[3] = {1e-4 * (double) k, 1e-5 * (double) (k % 3), 0.0};
    const double q[4] = {1.0, 0.0, 0.0, 0.0};
    fiber_items(rest_bead(t.tags[k], x, q, 5e-5), t.mols[k], 0, bonds_of(t, t.tags[k]), items);
  }
  std::vector<double> rows(items.size() * REST_ROW);
  return fiber_rows(items.data(), (int) items.size(), 1, false, MinimumImage(), rows.data());
}

Topology chain(int n, int64_t first, int64_t mol)
{
  Topology t;
  for (int k = 0; k < n; k++) {
    t.tags.push_back(first + k);
    t.mols.push_back(mol);
    if (k > 0) t.bonds.push_back({first + k - 1, first + k});
  }
  return t;
}

Topology join(const Topology &a, const Topology &b)
{
  Topology t = a;
  t.tags.insert(t.tags.end(), b.tags.begin(), b.tags.end());
  t.mols.insert(t.mols.end(), b.mols.begin(), b.mols.end());
  t.bonds.insert(t.bonds.end(), b.bonds.begin(), b.bonds.end());
  return t;
}

void test_molecules()
{
  for (int np : {1, 2, 3}) {
    // a chain, two chains in two molecules: no conflict, one resp. two fibers
    const Topology one = chain(5, 1, 1), two = join(chain(5, 1, 1), chain(4, 6, 2));
    CHECK(!conflict_of(one, np).found());
    CHECK(!conflict_of(two, np).found());
    // a bond joining molecules 1 and 2 (held by bead 6 of molecule 2): the pair, molecule of a first
    Topology joined = two;
    joined.bonds.push_back({6, 5});
    const RankFact c = conflict_of(joined, np);
    CHECK(c.found() && c.key == 5.0);
    CHECK(c.v[0] == 5 && c.v[1] == 6 && c.v[2] == 1 && c.v[3] == 2);
    CHECK(conflict_text(c.v) == "the bond between beads 5 and 6 joins molecules 1 and 2");
    // two such bonds: the one with the lowest first bead
    joined.bonds.push_back({2, 8});
    const RankFact c2 = conflict_of(joined, np);
    CHECK(c2.v[0] == 2 && c2.v[1] == 8 && c2.v[2] == 1 && c2.v[3] == 2);
  }
  FiberRowStats s = rows_of(chain(5, 1, 1));
  CHECK(s.failure.code == RestError::NONE && s.nchains == 1 && s.split_fiber == 0);
  s = rows_of(join(chain(5, 1, 1), chain(4, 6, 2)));
  CHECK(s.failure.code == RestError::NONE && s.nchains == 2);
  // two chains in one molecule: split, the molecule and its chains
  s = rows_of(join(chain(5, 1, 3), chain(4, 6, 3)));
  CHECK(s.split_fiber == 3 && s.split_chains == 2 && s.nchains == 0);
  const long long sv[4] = {s.split_fiber, s.split_chains, 0, 0};
  CHECK(split_text(sv) == "molecule 3 holds 2 chains");
  // a branch: bead 3 has a third neighbour (bead 6, held by bead 3: three bonds in the items)
  Topology branch = chain(5, 1, 1);
  branch.tags.push_back(6);
  branch.mols.push_back(1);
  branch.bonds.push_back({3, 6});
  s = rows_of(branch);
  CHECK(s.failure.code == RestError::BRANCH && s.failure.bead == 3 && s.failure.a == 3);
  // a ring
  Topology ring = chain(5, 1, 1);
  ring.bonds.push_back({5, 1});
  s = rows_of(ring);
  CHECK(s.failure.code == RestError::RING && s.failure.bead == 1);

  // a bead without molecule ID: the lowest such bead
  Topology unnamed = chain(5, 1, 1);
  unnamed.mols[3] = 0;
  unnamed.mols[2] = -2;
  std::vector<MoleculeItem> items;
  std::vector<int> procs;
  for (size_t k = 0; k < unnamed.tags.size(); k++)
    molecule_items(unnamed.tags[k], unnamed.mols[k], bonds_of(unnamed, unnamed.tags[k]), 2, items,
                   procs);
  const RankFact u = unnamed_bead(items);
  CHECK(u.found() && u.v[0] == 3 && u.v[1] == -2);
  CHECK(unnamed_text(u.v) == "bead 3 has molecule ID -2");
  CHECK(!unnamed_bead(std::vector<MoleculeItem>()).found());
}

// the adapters' reduction: the smallest code, then the smallest key among the ranks with it
RestFailure reduce(const std::vector<RestFailure> &ranks)
{
  int first = INT_MAX;
  for (const auto &f : ranks) first = std::min(first, failure_code(f));
  if (first == INT_MAX) return RestFailure{};
  RankFact best;
  for (const auto &f : ranks) {
    const RankFact r = failure_fact(f, first);
    if (r.key < best.key) best = r;
  }
  return failure_of(best);
}

void test_failure_choice()
{
  CHECK(failure_code(RestFailure{}) == INT_MAX);
  const RestFailure none{}, ring{RestError::RING, 4, 0, 0}, branch9{RestError::BRANCH, 9, 3, 0},
      branch7{RestError::BRANCH, 7, 4, 0}, fold{RestError::FOLD, 2, 1, 3};
  CHECK(reduce({none, none}).code == RestError::NONE);
  RestFailure g = reduce({ring, branch9, none, branch7, fold});
  CHECK(g.code == RestError::BRANCH && g.bead == 7 && g.a == 4);    // lowest code, then bead
  g = reduce({fold, none});
  CHECK(g.code == RestError::FOLD && g.bead == 2 && g.a == 1 && g.b == 3);
  CHECK(!failure_fact(ring, (int) RestError::BRANCH).found());    // not the first code
}

void test_links()
{
  // a rod 1-2 intact (both rows and a bond), a new bond 3-4, rod 5-6 without its bond, rod 7-8
  // whose bead 8 is gone, rod 9-10 whose bead 9 is gone; a bond 11-12 new too
  std::vector<LinkItem> items;
  std::vector<int> procs;
  const int np = 1;
  link_items(1, 0, 2, {2}, 0, np, items, procs);
  link_items(2, 1, 0, {}, 1, np, items, procs);
  link_items(4, 0, 0, {3}, 0, np, items, procs);
  link_items(5, 0, 6, {}, 0, np, items, procs);
  link_items(6, 5, 0, {}, 1, np, items, procs);
  link_items(7, 0, 8, {8}, 1, np, items, procs);
  link_items(10, 9, 0, {9}, 0, np, items, procs);
  link_items(12, 0, 0, {11}, 1, np, items, procs);
  CHECK(items.size() == procs.size());
  CHECK(items[0].a == 1 && items[0].b == 2 && items[0].kind == ROD_A && items[0].proc == 0);
  CHECK(items[2].a == 1 && items[2].b == 2 && items[2].kind == ROD_B && items[2].proc == 1);
  CHECK(items[1].kind == BOND);
  const LinkCheck c = check_links(items.data(), (int) items.size());
  CHECK(c.ncut == 3);
  CHECK(c.new_bond.found() && c.new_bond.v[0] == 3 && c.new_bond.v[1] == 4);
  CHECK(c.cut.found() && c.cut.v[0] == 5 && c.cut.v[1] == 6 && c.cut.v[2] == 0);
  CHECK(cut_text(c.cut.v, "fibers") == "the bond of the rod between beads 5 and 6 was deleted");
  // the rods to cut back to their holders: 5-6 at ranks 0 and 1, 7-8 at 1, 9-10 at 0
  CHECK(c.back.size() == 4 && c.dest.size() == 4);
  std::map<std::pair<int64_t, int>, int> back;
  for (size_t k = 0; k < c.back.size(); k++) {
    CHECK(c.back[k].proc == c.dest[k]);
    back[{c.back[k].a, c.dest[k]}]++;
  }
  CHECK((back[{5, 0}] == 1 && back[{5, 1}] == 1 && back[{7, 1}] == 1 && back[{9, 0}] == 1));
  const long long gone[4] = {7, 8, 8, 0}, gone_a[4] = {9, 10, 9, 0};
  CHECK(cut_text(gone, "g") ==
        "bead 8, the rod partner of bead 7, is gone (deleted, lost or removed from group g)");
  CHECK(cut_text(gone_a, "g").rfind("bead 9, the rod partner of bead 10,", 0) == 0);
  CHECK(cut_report("br", 3, "x", 4) == "fix beadrod br: 3 rods removed (x, ...): the fibers are "
                                        "cut there and keep their rest states; now 4 fibers\n");
  CHECK(cut_report("br", 1, "x", 4).find("(x):") != std::string::npos);
  const long long nb[4] = {3, 4, 0, 0};
  CHECK(new_bond_text("br", nb).rfind("Fix beadrod br: a new bond joins beads 3 and 4 since", 0) ==
        0);

  // cut_rods_to on the packed rows of a straight 3-bead chain: the middle bead loses its rod to
  // 3 and becomes an end; bead 3 loses its only rod and leaves the fibers
  std::vector<RestBead> beads;
  const double q[4] = {1.0, 0.0, 0.0, 0.0};
  for (int k = 0; k < 3; k++) {
    const double x[3] = {1e-4 * k, 0.0, 0.0};
    beads.push_back(rest_bead(k + 1, x, q, 5e-5));
  }
  const FiberChains chains = order_fibers(beads, {1, 2, 2, 3}, MinimumImage());
  std::vector<std::vector<double>> rows(3, std::vector<double>(REST_NVAL));
  for (int b = 0; b < 3; b++) pack_row(rest_row(beads, chains, b, false, MinimumImage()), rows[b].data());
  double *rp[3] = {rows[0].data(), rows[1].data(), rows[2].data()};
  const int mask[3] = {1, 1, 1};
  CHECK(fiber_starts(rp, mask, 1, 3) == 1);
  RestRow expect = unpack_row(rp[1]);
  cut_rod(expect, true);
  cut_rods_to(rp[1], 3);
  cut_rods_to(rp[2], 2);
  double packed[REST_NVAL];
  pack_row(expect, packed);
  bool same = true;
  for (int k = 0; k < REST_NVAL; k++) same = same && packed[k] == rp[1][k];
  CHECK(same);
  CHECK(rp[1][REST_NEXT] == 0.0 && rp[1][REST_PREV] == 1.0);
  bool zero = true;
  for (int k = 0; k < REST_NVAL; k++) zero = zero && rp[2][k] == 0.0;
  CHECK(zero);
  cut_rods_to(rp[0], 9);    // no rod to 9: unchanged
  CHECK(rp[0][REST_NEXT] == 2.0);
  CHECK(fiber_starts(rp, mask, 1, 3) == 1);
  const int outside[3] = {2, 1, 1};
  CHECK(fiber_starts(rp, outside, 1, 3) == 0);
}

void test_place_rows()
{
  std::vector<double> rows(3 * REST_ROW, 0.0);
  rows[0] = 12;
  rows[REST_ROW] = 5;
  rows[2 * REST_ROW] = 9;
  std::vector<int> where;
  CHECK(place_rows(rows.data(), 3, {5, 9, 12}, "br", where).empty());
  CHECK(where.size() == 3 && where[0] == 2 && where[1] == 0 && where[2] == 1);
  CHECK(place_rows(rows.data(), 3, {5, 12}, "br", where) ==
        "Fix beadrod br: rest state of bead 9 came to the wrong rank");
  CHECK(place_rows(rows.data(), 2, {5, 9, 12}, "br", where) ==
        "Fix beadrod br: 1 of 3 beads got no rest state");
}

void test_live_bonds()
{
  const int type[4] = {1, 0, 2, -1};
  const int partner[4] = {4, 5, 6, 7};
  std::vector<int64_t> out;
  live_bonds(4, type, partner, out);
  CHECK(out.size() == 2 && out[0] == 4 && out[1] == 6);
  live_bonds(4, type, partner, [](int t) { return t != 4; }, out);
  CHECK(out.size() == 1 && out[0] == 6);
  // a bead of three bonds: two in its item, the third in a bead-less item before it
  std::vector<FiberItem> items;
  const double x[3] = {1, 2, 3}, q[4] = {1, 0, 0, 0};
  fiber_items(rest_bead(3, x, q, 0.5), 8, 1, {4, 5, 6}, items);
  CHECK(items.size() == 2);
  CHECK(items[0].proc == 1 && items[0].nbond == 2 && items[0].partner[1] == 5);
  CHECK(items[1].proc == -1 && items[1].nbond == 1 && items[1].partner[0] == 6);
  CHECK(items[1].fiber == 8 && items[1].tag == 3 && items[0].x[2] == 3.0 && items[0].radius == 0.5);
  std::vector<int64_t> pairs;
  bond_pairs(3, {4, 6}, pairs);
  CHECK(pairs.size() == 4 && pairs[0] == 3 && pairs[1] == 4 && pairs[3] == 6);
}

}    // namespace

int main()
{
  test_molecules();
  test_failure_choice();
  test_links();
  test_place_rows();
  test_live_bonds();
  return vf_test::finish("fiber_topology");
}
