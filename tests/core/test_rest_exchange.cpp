// Core unit tests of the by-fiber step of the rest-state capture (src_fix/core/rest_exchange.*):
//  - pack_row / unpack_row: the same row, bit for bit;
//  - two fibers (a crimped fiber and a helix, molecules 7 and 4) as items in scrambled order, a
//    bead's bond in an item without a bead, owners on 3 ranks: rows_per_owner counts the beads
//    of each owner, fiber_rows groups the rows by owner and each row is that of the fiber ordered
//    alone (order_fibers + rest_row), bit for bit; the stats: 2 chains, rodmax / rodmin of both;
//  - a molecule of two chains: noted (lowest such molecule, chain count), its rows zero but the
//    atom ID; a branched fiber: its failure (BRANCH, the bead), the other fibers' rows as before.
#include "check.h"
#include "rest_exchange.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

using namespace vf;

namespace {

struct Fiber {
  std::vector<RestBead> beads;
  std::vector<int64_t> bonds;
};

Fiber make_fiber(int n, int64_t first, bool helix)
{
  Fiber f;
  for (int k = 0; k < n; k++) {
    RestBead b{};
    b.tag = first + k;
    if (helix) {
      b.x[0] = 1e-4 * std::cos(0.4 * k);
      b.x[1] = 1e-4 * std::sin(0.4 * k);
      b.x[2] = 2e-5 * k;
    } else {
      b.x[0] = 1e-4 * k;
      b.x[1] = 1e-4 * std::sin(2 * M_PI * 1e-4 * k / 5e-4);
    }
    const double a = 0.3 * k;    // some bead orientation
    b.quat[0] = std::cos(a);
    b.quat[3] = std::sin(a);
    b.radius = 1e-5 * (1.0 + 0.1 * (k % 3));
    f.beads.push_back(b);
    if (k > 0) {
      f.bonds.push_back(first + k - 1);
      f.bonds.push_back(first + k);
    }
  }
  return f;
}

// the items of a fiber: each bead with the bonds to its neighbours of higher ID; the bead
// `alone` sends its bond in an item without a bead
void add_items(const Fiber &f, int64_t mol, int nprocs, int64_t alone, std::vector<FiberItem> &items)
{
  for (const RestBead &b : f.beads) {
    FiberItem it{};
    it.fiber = mol;
    it.tag = b.tag;
    it.proc = (int) (b.tag % nprocs);
    std::copy(b.x, b.x + 3, it.x);
    std::copy(b.quat, b.quat + 4, it.quat);
    it.radius = b.radius;
    FiberItem bond = it;
    bond.proc = -1;
    for (size_t k = 0; k < f.bonds.size(); k += 2)
      if (f.bonds[k] == b.tag) (b.tag == alone ? bond : it).partner[(b.tag == alone ? bond : it).nbond++] = f.bonds[k + 1];
    items.push_back(it);
    if (bond.nbond) items.push_back(bond);
  }
}

// the packed rows of a fiber ordered alone, by atom ID
std::vector<std::vector<double>> alone_rows(const Fiber &f, double &rodmax, double &rodmin)
{
  const FiberChains c = order_fibers(f.beads, f.bonds, {});
  CHECK(c.failure.code == RestError::NONE && c.nchains == 1);
  rodmax = c.rodmax;
  rodmin = c.rodmin;
  std::vector<std::vector<double>> rows;
  for (int b = 0; b < (int) f.beads.size(); b++) {
    std::vector<double> r(REST_ROW);
    r[0] = (double) f.beads[b].tag;
    pack_row(rest_row(f.beads, c, b, false, {}), r.data() + 1);
    rows.push_back(r);
  }
  return rows;
}

}    // namespace

int main()
{
  const int np = 3;
  const Fiber crimp = make_fiber(21, 1, false), helix = make_fiber(31, 1000, true);
  {    // pack / unpack
    const FiberChains c = order_fibers(helix.beads, helix.bonds, {});
    const RestRow r = rest_row(helix.beads, c, 5, false, {});
    double packed[REST_NVAL];
    pack_row(r, packed);
    const RestRow back = unpack_row(packed);
    CHECK(std::memcmp(&r, &back, sizeof(RestRow)) == 0);
  }
  double max1, min1, max2, min2;
  std::vector<std::vector<double>> ref = alone_rows(crimp, max1, min1), ref2 = alone_rows(helix, max2, min2);
  ref.insert(ref.end(), ref2.begin(), ref2.end());

  std::vector<FiberItem> items;
  add_items(crimp, 7, np, 5, items);
  add_items(helix, 4, np, 1010, items);
  std::mt19937 rng(12345);
  std::shuffle(items.begin(), items.end(), rng);
  const std::vector<int> count = rows_per_owner(items.data(), (int) items.size(), np);
  CHECK(count.size() == 3u);
  for (int p = 0; p < np; p++) {
    int n = 0;
    for (const auto &r : ref) n += (int64_t) r[0] % np == p;
    CHECK(count[p] == n);
  }
  std::vector<double> rows(ref.size() * REST_ROW, -1.0);
  FiberRowStats s = fiber_rows(items.data(), (int) items.size(), np, false, {}, rows.data());
  CHECK(s.failure.code == RestError::NONE && s.split_fiber == 0 && s.nchains == 2);
  CHECK(s.rodmax == std::max(max1, max2) && s.rodmin == std::min(min1, min2));
  CHECK(s.bytes > 0);
  for (size_t k = 0, p = 0, seen = 0; k < ref.size(); k++, seen++) {
    while (seen == (size_t) count[p]) {
      p++;
      seen = 0;
    }
    const double *r = rows.data() + k * REST_ROW;
    CHECK((int64_t) r[0] % np == (int64_t) p);    // grouped by owner
    auto want = std::find_if(ref.begin(), ref.end(), [&](const std::vector<double> &w) { return w[0] == r[0]; });
    CHECK(want != ref.end() && std::memcmp(want->data(), r, REST_ROW * sizeof(double)) == 0);
  }

  // molecule 9 holds two chains, molecule 3 a branch (bead 2003 bonded to 2006 too)
  const Fiber two_a = make_fiber(6, 500, false), two_b = make_fiber(6, 600, true);
  Fiber branch = make_fiber(8, 2000, false);
  branch.bonds.push_back(2003);
  branch.bonds.push_back(2006);
  std::vector<FiberItem> more = items;
  add_items(two_a, 9, np, 0, more);
  add_items(two_b, 9, np, 0, more);
  add_items(branch, 3, np, 0, more);
  std::vector<double> rows2((ref.size() + 20) * REST_ROW, -1.0);
  s = fiber_rows(more.data(), (int) more.size(), np, false, {}, rows2.data());
  CHECK(s.split_fiber == 9 && s.split_chains == 2 && s.nchains == 2);
  CHECK(s.failure.code == RestError::BRANCH && s.failure.bead == 2003);
  int zero = 0, same = 0;
  for (size_t k = 0; k < ref.size() + 20; k++) {
    const double *r = rows2.data() + k * REST_ROW;
    const int64_t t = (int64_t) r[0];
    if (t >= 500 && t < 1000) {
      bool z = true;
      for (int v = 1; v < REST_ROW; v++) z = z && r[v] == 0.0;
      zero += z;
    } else if (t >= 2000) {
      zero += r[1] == 0.0 && r[2] == 0.0;
    } else {
      auto want = std::find_if(ref.begin(), ref.end(), [&](const std::vector<double> &w) { return w[0] == r[0]; });
      same += want != ref.end() && std::memcmp(want->data(), r, REST_ROW * sizeof(double)) == 0;
    }
  }
  CHECK(zero == 20 && same == (int) ref.size());
  return vf_test::finish("test_rest_exchange");
}
