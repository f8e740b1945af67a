// Whether the bonds and molecule IDs make the fibers (fiber_topology.h)
#include "fiber_topology.h"

#include <algorithm>
#include <climits>
#include <utility>

namespace vf {

namespace {
std::string str(long long v)
{
  return std::to_string(v);
}
}    // namespace

void molecule_items(int64_t tag, int64_t mol, const std::vector<int64_t> &bonds, int nprocs,
                    std::vector<MoleculeItem> &items, std::vector<int> &procs)
{
  items.push_back({tag, mol, 0});
  procs.push_back((int) (tag % nprocs));
  for (int64_t j : bonds) {
    items.push_back({j, mol, tag});
    procs.push_back((int) (j % nprocs));
  }
}

RankFact unnamed_bead(const std::vector<MoleculeItem> &items)
{
  RankFact f;
  for (const MoleculeItem &it : items)
    if (it.partner == 0 && it.fiber <= 0 && it.tag < f.key) {
      f.key = (double) it.tag;
      f.v[0] = it.tag;
      f.v[1] = it.fiber;
    }
  return f;
}

RankFact molecule_conflict(const MoleculeItem *in, int n, std::size_t &bytes)
{
  std::vector<std::pair<int64_t, int64_t>> molecule;    // (atom ID, molecule ID) of the beads
  for (int k = 0; k < n; k++)
    if (in[k].partner == 0) molecule.emplace_back(in[k].tag, in[k].fiber);
  std::sort(molecule.begin(), molecule.end());
  RankFact f;
  long long *c = f.v;
  for (int k = 0; k < n; k++) {
    const MoleculeItem &it = in[k];
    if (it.partner == 0) continue;
    auto m = std::lower_bound(molecule.begin(), molecule.end(),
                              std::pair<int64_t, int64_t>{it.tag, INT64_MIN});
    if (m == molecule.end() || m->first != it.tag || m->second == it.fiber) continue;
    const int64_t a = std::min(it.tag, it.partner), b = std::max(it.tag, it.partner);
    if (c[0] == 0 || a < c[0]) {
      const bool fwd = a == it.partner;    // molecule of a first
      c[0] = a;
      c[1] = b;
      c[2] = fwd ? it.fiber : m->second;
      c[3] = fwd ? m->second : it.fiber;
    }
  }
  if (c[0] > 0) f.key = (double) c[0];
  bytes = molecule.capacity() * sizeof(molecule[0]);
  return f;
}

std::string unnamed_text(const long long v[4])
{
  return "bead " + str(v[0]) + " has molecule ID " + str(v[1]);
}

std::string conflict_text(const long long v[4])
{
  return "the bond between beads " + str(v[0]) + " and " + str(v[1]) + " joins molecules " +
      str(v[2]) + " and " + str(v[3]);
}

std::string split_text(const long long v[4])
{
  return "molecule " + str(v[0]) + " holds " + str(v[1]) + " chains";
}

/* ---------------------------------------------------------------------- */

RestBead rest_bead(int64_t tag, const double x[3], const double quat[4], double radius)
{
  RestBead b{};
  b.tag = tag;
  for (int k = 0; k < 3; k++) b.x[k] = x[k];
  for (int k = 0; k < 4; k++) b.quat[k] = quat[k];
  b.radius = radius;
  return b;
}

void fiber_items(const RestBead &b, int64_t fiber, int proc, const std::vector<int64_t> &bonds,
                 std::vector<FiberItem> &items)
{
  FiberItem it{};
  it.fiber = fiber;
  it.tag = b.tag;
  it.proc = proc;
  for (int k = 0; k < 3; k++) it.x[k] = b.x[k];
  for (int k = 0; k < 4; k++) it.quat[k] = b.quat[k];
  it.radius = b.radius;
  for (int64_t j : bonds) {
    if (it.nbond == 2) {
      items.push_back(it);
      it.proc = -1;
      it.nbond = 0;
    }
    it.partner[it.nbond++] = j;
  }
  items.push_back(it);
}

void bond_pairs(int64_t tag, const std::vector<int64_t> &bonds, std::vector<int64_t> &pairs)
{
  for (int64_t j : bonds) {
    pairs.push_back(tag);
    pairs.push_back(j);
  }
}

FiberChains gathered_rows(const std::vector<RestBead> &all, const std::vector<int64_t> &allpairs,
                          int offset, const std::vector<int> &local, bool straight,
                          const MinimumImage &min_image, double *const *rows, std::size_t &bytes)
{
  FiberChains chains = order_fibers(all, allpairs, min_image);
  bytes = all.capacity() * sizeof(RestBead) + allpairs.capacity() * sizeof(int64_t) + chains.bytes;
  if (chains.failure.code == RestError::NONE)
    for (std::size_t b = 0; b < local.size(); b++)
      pack_row(rest_row(all, chains, offset + (int) b, straight, min_image), rows[local[b]]);
  return chains;
}

std::string place_rows(const double *rows, int nrows, const std::vector<int64_t> &tags,
                       const std::string &id, std::vector<int> &where)
{
  std::vector<std::pair<int64_t, int>> owner(tags.size());    // (atom ID, index)
  for (std::size_t b = 0; b < tags.size(); b++) owner[b] = {tags[b], (int) b};
  std::sort(owner.begin(), owner.end());
  where.assign(nrows, -1);
  for (int k = 0; k < nrows; k++) {
    const int64_t t = (int64_t) rows[(std::size_t) k * REST_ROW];
    auto it = std::lower_bound(owner.begin(), owner.end(), std::pair<int64_t, int>{t, -1});
    if (it == owner.end() || it->first != t)
      return "Fix beadrod " + id + ": rest state of bead " + str(t) + " came to the wrong rank";
    where[k] = it->second;
  }
  if (nrows != (int) tags.size())
    return "Fix beadrod " + id + ": " + str((long long) tags.size() - nrows) + " of " +
        str((long long) tags.size()) + " beads got no rest state";
  return "";
}

int failure_code(const RestFailure &f)
{
  return f.code == RestError::NONE ? INT_MAX : (int) f.code;
}

RankFact failure_fact(const RestFailure &f, int first_code)
{
  RankFact r;
  if (failure_code(f) == first_code) r.key = (double) f.bead;
  r.v[0] = (long long) f.code;
  r.v[1] = f.bead;
  r.v[2] = f.a;
  r.v[3] = f.b;
  return r;
}

RestFailure failure_of(const RankFact &fact)
{
  return RestFailure{(RestError) fact.v[0], fact.v[1], fact.v[2], fact.v[3]};
}

/* ---------------------------------------------------------------------- */

void link_items(int64_t tag, int64_t prev, int64_t next, const std::vector<int64_t> &bonds,
                int me, int nprocs, std::vector<LinkItem> &items, std::vector<int> &procs)
{
  auto add = [&](int64_t u, int kind_low, int kind_high) {
    const int64_t a = std::min(tag, u), b = std::max(tag, u);
    items.push_back({a, b, tag == a ? kind_low : kind_high, me});
    procs.push_back((int) (a % nprocs));
  };
  for (int64_t u : {prev, next})
    if (u != 0) add(u, ROD_A, ROD_B);
  for (int64_t u : bonds) add(u, BOND, BOND);
}

LinkCheck check_links(const LinkItem *in, int n)
{
  std::vector<int> order(n);
  for (int k = 0; k < n; k++) order[k] = k;
  std::sort(order.begin(), order.end(), [&](int x, int y) {
    return in[x].a < in[y].a || (in[x].a == in[y].a && in[x].b < in[y].b);
  });
  LinkCheck out;
  for (int first = 0, last = 0; first < n; first = last) {
    const int64_t a = in[order[first]].a, b = in[order[first]].b;
    int holders = 0;
    for (last = first; last < n && in[order[last]].a == a && in[order[last]].b == b; last++)
      holders |= in[order[last]].kind;
    const LinkFate fate = link_fate(holders);
    if (fate == LinkFate::INTACT) continue;
    if (fate == LinkFate::NEW_BOND) {
      if (!out.new_bond.found()) {    // pairs in increasing order: the first is the lowest
        out.new_bond.key = (double) a;
        out.new_bond.v[0] = a;
        out.new_bond.v[1] = b;
      }
      continue;
    }
    if (out.ncut++ == 0) {
      out.cut.key = (double) a;
      out.cut.v[0] = a;
      out.cut.v[1] = b;
      out.cut.v[2] = fate == LinkFate::A_GONE ? a : fate == LinkFate::B_GONE ? b : 0;
    }
    for (int k = first; k < last; k++)
      if (in[order[k]].kind != BOND) {
        out.back.push_back({a, b, 0, in[order[k]].proc});
        out.dest.push_back(in[order[k]].proc);
      }
  }
  return out;
}

void cut_rods_to(double *row, int64_t partner)
{
  for (int side : {REST_PREV, REST_NEXT})
    if ((int64_t) row[side] == partner) {
      RestRow r = unpack_row(row);
      cut_rod(r, side == REST_NEXT);
      pack_row(r, row);
    }
}

int fiber_starts(const double *const *rows, const int *mask, int groupbit, int n)
{
  int count = 0;
  for (int i = 0; i < n; i++)
    if ((mask[i] & groupbit) && rows[i][REST_PREV] == 0.0 && rows[i][REST_NEXT] != 0.0) count++;
  return count;
}

std::string cut_text(const long long v[4], const std::string &group)
{
  if (v[2] == 0) return "the bond of the rod between beads " + str(v[0]) + " and " + str(v[1]) +
      " was deleted";
  return "bead " + str(v[2]) + ", the rod partner of bead " + str(v[2] == v[0] ? v[1] : v[0]) +
      ", is gone (deleted, lost or removed from group " + group + ")";
}

std::string cut_report(const std::string &id, int ncut, const std::string &first, int nfibers)
{
  return "fix beadrod " + id + ": " + str(ncut) + " rods removed (" + first +
      (ncut > 1 ? ", ..." : "") + "): the fibers are cut there and keep their rest states; now " +
      str(nfibers) + " fibers\n";
}

std::string new_bond_text(const std::string &id, const long long v[4])
{
  return "Fix beadrod " + id + ": a new bond joins beads " + str(v[0]) + " and " + str(v[1]) +
      " since the rest state was captured, and a new rod has no rest state: unfix the fix and "
      "define it again to capture a new one";
}

}    // namespace vf
