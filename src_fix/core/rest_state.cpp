#include "rest_state.h"

#include "beadrod.h"
#include "vec3.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace vf {

namespace {

// delta from bead a to bead b
void delta(const std::vector<RestBead> &beads, int a, int b, const MinimumImage &min_image,
           double d[3])
{
  sub3(beads[b].x, beads[a].x, d);
  if (min_image) min_image(d);
}

}    // namespace

FiberChains order_fibers(const std::vector<RestBead> &beads, const std::vector<int64_t> &bonds,
                         const MinimumImage &min_image)
{
  const int nb = (int) beads.size();
  FiberChains out;
  out.rodmin = HUGE_VAL;
  auto fail = [&](RestError code, int64_t bead, int64_t a = 0, int64_t b = 0) {
    out.failure = RestFailure{code, bead, a, b};
    return out;
  };

  // beads by increasing atom ID
  std::vector<std::pair<int64_t, int>> by_tag(nb);
  for (int b = 0; b < nb; b++) by_tag[b] = {beads[b].tag, b};
  std::sort(by_tag.begin(), by_tag.end());
  auto find = [&](int64_t tag) {
    auto it = std::lower_bound(by_tag.begin(), by_tag.end(), std::pair<int64_t, int>{tag, -1});
    return it != by_tag.end() && it->first == tag ? it->second : -1;
  };

  // distinct bonds between two of the beads
  std::vector<std::pair<int, int>> pairs;
  for (std::size_t m = 0; m + 1 < bonds.size(); m += 2) {
    const int a = find(bonds[m]), b = find(bonds[m + 1]);
    if (a < 0 || b < 0 || a == b) continue;
    pairs.emplace_back(std::min(a, b), std::max(a, b));
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());

  // bonded neighbours: their count and the first two
  std::vector<int> count(nb, 0), nbr(2 * nb, -1);
  for (const auto &[a, b] : pairs)
    for (auto [p, q] : {std::pair<int, int>{a, b}, {b, a}}) {
      if (count[p] < 2) nbr[2 * p + count[p]] = q;
      count[p]++;
    }
  out.bytes = by_tag.capacity() * sizeof(by_tag[0]) + pairs.capacity() * sizeof(pairs[0]) +
      (count.capacity() + nbr.capacity()) * sizeof(int);
  for (const auto &[tag, b] : by_tag)
    if (beads[b].radius <= 0.0) return fail(RestError::ZERO_RADIUS, tag);
  for (const auto &[tag, b] : by_tag)
    if (count[b] == 0) return fail(RestError::NO_BOND, tag);
  for (const auto &[tag, b] : by_tag)
    if (count[b] > 2) return fail(RestError::BRANCH, tag, count[b]);
  std::vector<std::pair<int, int>>().swap(pairs);

  // the chains: prev/next of every bead, from the end with the lower atom ID
  out.prev.assign(nb, -1);
  out.next.assign(nb, -1);
  std::vector<int> chain_start;
  for (const auto &kv : by_tag) {
    const int start = kv.second;
    if (out.prev[start] >= 0 || out.next[start] >= 0 || count[start] != 1) continue;
    chain_start.push_back(start);
    int cur = start, last = -1;
    while (true) {
      int nxt = -1;
      for (int k = 0; k < count[cur]; k++)
        if (nbr[2 * cur + k] != last) nxt = nbr[2 * cur + k];
      if (nxt < 0) break;
      out.next[cur] = nxt;
      out.prev[nxt] = cur;
      last = cur;
      cur = nxt;
    }
  }
  for (const auto &[tag, b] : by_tag)
    if (out.prev[b] < 0 && out.next[b] < 0) return fail(RestError::RING, tag);    // not reached
  out.nchains = (int) chain_start.size();

  // rest rods
  for (const auto &[tag, b] : by_tag) {
    if (out.next[b] < 0) continue;
    double d[3];
    delta(beads, b, out.next[b], min_image, d);
    const double l = len3(d);
    if (l <= 1.0e-9 * beads[b].radius) return fail(RestError::ZERO_ROD, tag, beads[out.next[b]].tag);
    out.rodmax = std::max(out.rodmax, l);
    out.rodmin = std::min(out.rodmin, l);
  }

  // tangents: the chord of the neighbours (the rod at a fiber end), the definition the bead
  // alignment holds the axis to at run time, so the rest state carries no load whatever the rod
  // lengths
  out.tangent.assign(3 * nb, 0.0);
  out.normal.assign(3 * nb, 0.0);
  out.bytes += (out.prev.capacity() + out.next.capacity() + chain_start.capacity()) * sizeof(int) +
      (out.tangent.capacity() + out.normal.capacity()) * sizeof(double);
  for (const auto &[tag, b] : by_tag) {
    const int p = out.prev[b] >= 0 ? out.prev[b] : b, q = out.next[b] >= 0 ? out.next[b] : b;
    double *t = &out.tangent[3 * b];
    delta(beads, p, q, min_image, t);
    if (normalize3(t) <= 1.0e-9 * beads[b].radius)
      return fail(RestError::FOLD, tag, beads[p].tag, beads[q].tag);
  }

  // material normals parallel-transported along each fiber, space frame
  for (int start : chain_start)
    for (int b = start, a = -1; b >= 0; a = b, b = out.next[b]) {
      const double *t = &out.tangent[3 * b];
      if (a < 0) initial_normal(t, &out.normal[3 * b]);
      else transport_normal(&out.tangent[3 * a], t, &out.normal[3 * a], &out.normal[3 * b]);
    }
  return out;
}

RestRow rest_row(const std::vector<RestBead> &beads, const FiberChains &chains, int b,
                 bool straight, const MinimumImage &min_image)
{
  RestRow row{};
  const int p = chains.prev[b], n = chains.next[b];
  const RestBead &bead = beads[b];
  double dp[3] = {0.0, 0.0, 0.0}, dn[3] = {0.0, 0.0, 0.0};
  if (p >= 0) {
    row.prev = beads[p].tag;
    delta(beads, b, p, min_image, dp);
    row.lprev = len3(dp);
    row.dprev = beads[p].radius + bead.radius;
  }
  if (n >= 0) {
    row.next = beads[n].tag;
    delta(beads, b, n, min_image, dn);
    row.lnext = len3(dn);
    row.dnext = beads[n].radius + bead.radius;
  }
  const double *tan = &chains.tangent[3 * b], *eta = &chains.normal[3 * b];
  quat_rotate_inv(bead.quat, tan, row.e3);
  quat_rotate_inv(bead.quat, eta, row.eta);
  if (straight) return row;
  if (p >= 0 && n >= 0) {    // rest bending offset, body frame of the central bead
    const double lam = row.lprev / (row.lprev + row.lnext);
    double d0[3];
    for (int k = 0; k < 3; k++) d0[k] = -((1.0 - lam) * dp[k] + lam * dn[k]);
    quat_rotate_inv(bead.quat, d0, row.d0);
  }
  if (n >= 0) {    // rest twist of rod b-n, from the space-frame material frames
    const double zero[3] = {0.0, 0.0, 0.0};
    const RodState si{zero, zero, zero, bead.quat, tan, eta};
    const RodState sn{dn, zero, zero, beads[n].quat, &chains.tangent[3 * n],
                      &chains.normal[3 * n]};
    row.phi0 = rod_twist(si, sn);
  }
  return row;
}

std::string rest_error_text(const RestFailure &f, const std::string &group)
{
  const std::string bead = "bead " + std::to_string(f.bead);
  switch (f.code) {
    case RestError::NONE: return "";
    case RestError::ZERO_RADIUS:
      return bead + " has zero radius: the bead diameter is the fiber diameter";
    case RestError::NO_BOND:
      return bead + " has no bond to another bead of group " + group +
          ": each fiber must be a chain of bonded beads";
    case RestError::BRANCH:
      return bead + " has " + std::to_string(f.a) + " bonded neighbours: a fiber is an "
          "unbranched chain";
    case RestError::RING:
      return bead + " belongs to a closed ring of bonds: a fiber needs two free ends";
    case RestError::ZERO_ROD:
      return "rod between beads " + std::to_string(f.bead) + " and " + std::to_string(f.a) +
          " has zero length";
    case RestError::FOLD:
      return bead + ": its neighbours " + std::to_string(f.a) + " and " + std::to_string(f.b) +
          " coincide, so its tangent (their chord) is undefined: a fiber cannot fold back onto "
          "itself at one bead";
  }
  return "";
}

LinkFate link_fate(int holders)
{
  if (!(holders & (ROD_A | ROD_B))) return LinkFate::NEW_BOND;
  if (!(holders & ROD_A)) return LinkFate::A_GONE;
  if (!(holders & ROD_B)) return LinkFate::B_GONE;
  return holders & BOND ? LinkFate::INTACT : LinkFate::BOND_DELETED;
}

// the rest rods follow from the stored rest state: with chord length c and unit chord e3 the
// rods are dp = -d0 - lam c e3 and dn = -d0 + (1 - lam) c e3, c from |dn| = lnext
void cut_rod(RestRow &r, bool next)
{
  if (r.prev != 0 && r.next != 0) {
    const double lam = r.lprev / (r.lprev + r.lnext);
    const double a = (1.0 - lam) * (1.0 - lam), bq = -2.0 * (1.0 - lam) * dot3(r.d0, r.e3);
    const double cq = dot3(r.d0, r.d0) - r.lnext * r.lnext;
    const double chord = (-bq + std::sqrt(std::max(bq * bq - 4.0 * a * cq, 0.0))) / (2.0 * a);
    double axis[3], eta[3];
    for (int k = 0; k < 3; k++)
      axis[k] = next ? r.d0[k] + lam * chord * r.e3[k]             // -dp: from prev to this bead
                     : -r.d0[k] + (1.0 - lam) * chord * r.e3[k];    // dn
    normalize3(axis);
    transport_normal(r.e3, axis, r.eta, eta);
    copy3(axis, r.e3);
    copy3(eta, r.eta);
    r.d0[0] = r.d0[1] = r.d0[2] = 0.0;
    if (next) {
      r.next = 0;
      r.lnext = r.dnext = r.phi0 = 0.0;
    } else {
      r.prev = 0;
      r.lprev = r.dprev = 0.0;
    }
  } else {
    r = RestRow{};
  }
}

}    // namespace vf
