// Rest state by fiber: the rows of whole fibers grouped by owner (rest_exchange.h)
#include "rest_exchange.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace vf {

void pack_row(const RestRow &r, double *row)
{
  row[0] = (double) r.prev;
  row[1] = (double) r.next;
  row[2] = r.lprev;
  row[3] = r.lnext;
  row[4] = r.dprev;
  row[5] = r.dnext;
  for (int k = 0; k < 3; k++) {
    row[6 + k] = r.d0[k];
    row[10 + k] = r.e3[k];
    row[13 + k] = r.eta[k];
  }
  row[9] = r.phi0;
}

RestRow unpack_row(const double *row)
{
  RestRow r;
  r.prev = (int64_t) row[0];
  r.next = (int64_t) row[1];
  r.lprev = row[2];
  r.lnext = row[3];
  r.dprev = row[4];
  r.dnext = row[5];
  for (int k = 0; k < 3; k++) {
    r.d0[k] = row[6 + k];
    r.e3[k] = row[10 + k];
    r.eta[k] = row[13 + k];
  }
  r.phi0 = row[9];
  return r;
}

std::vector<int> rows_per_owner(const FiberItem *items, int n, int nprocs)
{
  std::vector<int> count(nprocs, 0);
  for (int k = 0; k < n; k++)
    if (items[k].proc >= 0) count[items[k].proc]++;
  return count;
}

FiberRowStats fiber_rows(const FiberItem *in, int n, int nprocs, bool straight,
                         const MinimumImage &min_image, double *rows)
{
  FiberRowStats s;
  s.rodmin = HUGE_VAL;
  std::vector<int> order(n);
  for (int k = 0; k < n; k++) order[k] = k;
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return in[a].fiber < in[b].fiber; });
  const std::vector<int> count = rows_per_owner(in, n, nprocs);
  std::vector<std::size_t> offset(nprocs, 0);
  std::size_t nbeads = count.empty() ? 0 : (std::size_t) count[0];
  for (int p = 1; p < nprocs; p++) {
    offset[p] = offset[p - 1] + count[p - 1];
    nbeads += count[p];
  }
  if (nbeads > 0) memset(rows, 0, nbeads * REST_ROW * sizeof(double));
  std::size_t peak = 0;
  std::vector<RestBead> beads;
  std::vector<int64_t> bonds;
  std::vector<int> owner;
  for (int first = 0, last = 0; first < n; first = last) {
    const int64_t fiber = in[order[first]].fiber;
    beads.clear();
    bonds.clear();
    owner.clear();
    for (last = first; last < n && in[order[last]].fiber == fiber; last++) {
      const FiberItem &it = in[order[last]];
      if (it.proc >= 0) {
        RestBead b{};
        b.tag = it.tag;
        for (int k = 0; k < 3; k++) b.x[k] = it.x[k];
        for (int k = 0; k < 4; k++) b.quat[k] = it.quat[k];
        b.radius = it.radius;
        beads.push_back(b);
        owner.push_back(it.proc);
      }
      for (int k = 0; k < it.nbond; k++) {
        bonds.push_back(it.tag);
        bonds.push_back(it.partner[k]);
      }
    }
    const FiberChains chains = order_fibers(beads, bonds, min_image);
    peak = std::max(peak, chains.bytes + beads.capacity() * sizeof(RestBead) +
                              bonds.capacity() * sizeof(int64_t) + owner.capacity() * sizeof(int));
    bool ok = true;
    if (chains.failure.code != RestError::NONE) {
      const RestFailure &f = chains.failure, &g = s.failure;
      if (g.code == RestError::NONE || f.code < g.code || (f.code == g.code && f.bead < g.bead))
        s.failure = f;
      ok = false;
    } else if (chains.nchains != 1) {
      if (s.split_fiber == 0 || fiber < s.split_fiber) {
        s.split_fiber = fiber;
        s.split_chains = chains.nchains;
      }
      ok = false;
    } else {
      s.nchains++;
      s.rodmax = std::max(s.rodmax, chains.rodmax);
      s.rodmin = std::min(s.rodmin, chains.rodmin);
    }
    for (int b = 0; b < (int) beads.size(); b++) {
      double *r = rows + (offset[owner[b]]++) * REST_ROW;
      r[0] = (double) beads[b].tag;
      if (ok) pack_row(rest_row(beads, chains, b, straight, min_image), r + 1);
    }
  }
  s.bytes = order.capacity() * sizeof(int) + peak;
  return s;
}

}    // namespace vf
