// Core unit tests of the rest state of whole fibers (src_fix/core/rest_state.*):
//  - a crimped fiber (planar, rods of unequal length), three beads with rods of 0.1 and 0.2 mm
//    at 60 degrees, a 180-degree hairpin and a helix: the chain runs from the end with the lower
//    atom ID; rest lengths and diameters are those of the geometry (1e-15); the bending offset
//    is r_b - [(1 - lam) r_a + lam r_c] in the body frame (1e-14 of the rod); axes and normals
//    are unit and normal to each other (1e-14); a planar fiber has no rest twist (1e-13 rad),
//    the helix has one;
//  - rigid motion (positions turned and moved, orientations turned with them, arbitrary bead
//    orientations): neighbours, lengths, diameters, bending offsets, rest axes and rest twists
//    unchanged (1e-12 relative; the material normal starts from the global z axis and may turn);
//  - scrambled input (beads, bonds and bond directions shuffled, bonds listed twice) and several
//    fibers in one call give the same rows bit for bit as one ordered fiber per call;
//  - rest straight: no bending offsets or rest twists, the rest as rest geometry;
//  - the minimum-image callback is applied to every difference (a fiber across a periodic wall);
//  - invalid input: each RestError with its bead(s) and text; of two, the first in the order of
//    RestError (a zero rod of one fiber before a fold of another with lower IDs);
//  - topology changes: link_fate of every combination of holders; a fiber cut at each of its
//    rods (cut_rod on both beads): the other rows unchanged bit for bit, each new end with its
//    rest axis on its remaining rod, a unit normal normal to it and no bending offset (1e-12),
//    a bead that loses its only rod a zero row; for planar fibers (normals along z on every
//    transport path) the rows equal those of the two pieces captured anew (1e-12).
#include "check.h"
#include "rest_state.h"
#include "vec3.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <vector>

using namespace vf;

namespace {

const double RADIUS = 1e-5;

struct Fiber {
  std::vector<RestBead> beads;
  std::vector<int64_t> bonds;
};

// beads at the points with IDs first, first + 1, ... (identity orientations) and rods between
// successive ones
Fiber make_fiber(const std::vector<std::array<double, 3>> &pts, int64_t first = 1)
{
  Fiber f;
  for (size_t k = 0; k < pts.size(); k++) {
    RestBead b{};
    b.tag = first + (int64_t) k;
    copy3(pts[k].data(), b.x);
    b.quat[0] = 1.0;
    b.radius = RADIUS * (1.0 + 0.1 * (double) (k % 3));
    f.beads.push_back(b);
    if (k > 0) {
      f.bonds.push_back(first + (int64_t) k - 1);
      f.bonds.push_back(first + (int64_t) k);
    }
  }
  return f;
}

std::vector<std::array<double, 3>> crimped()
{
  std::vector<std::array<double, 3>> p;
  for (int k = 0; k <= 20; k++) {
    const double x = 1e-4 * k;
    p.push_back({x, 1e-4 * std::sin(2 * PI * x / 5e-4), 0.0});
  }
  return p;
}
std::vector<std::array<double, 3>> three_beads()
{
  return {{0.0, 0.0, 0.0}, {1e-4, 0.0, 0.0}, {2e-4, 1.732e-4, 0.0}};
}
std::vector<std::array<double, 3>> hairpin()
{
  std::vector<std::array<double, 3>> p;
  for (int k = 4; k >= 1; k--) p.push_back({-7.5e-5 * k, 1e-4, 0.0});
  for (int k = 0; k <= 12; k++) {
    const double a = PI / 2 - PI * k / 12;
    p.push_back({1e-4 * std::cos(a), 1e-4 * std::sin(a), 0.0});
  }
  for (int k = 1; k <= 4; k++) p.push_back({-7.5e-5 * k, -1e-4, 0.0});
  return p;
}
std::vector<std::array<double, 3>> helix()
{
  std::vector<std::array<double, 3>> p;
  for (int k = 0; k <= 30; k++) {
    const double a = 0.4 * k;
    p.push_back({1e-4 * std::cos(a), 1e-4 * std::sin(a), 2e-5 * k});
  }
  return p;
}

std::vector<RestRow> rows_of(const Fiber &f, bool straight = false, const MinimumImage &mi = {})
{
  const FiberChains c = order_fibers(f.beads, f.bonds, mi);
  CHECK(c.failure.code == RestError::NONE);
  std::vector<RestRow> rows;
  for (int b = 0; b < (int) f.beads.size(); b++) rows.push_back(rest_row(f.beads, c, b, straight, mi));
  return rows;
}

bool same_bits(const RestRow &a, const RestRow &b) { return std::memcmp(&a, &b, sizeof(RestRow)) == 0; }

void random_unit_quat(double q[4])
{
  double n = 0.0;
  for (int k = 0; k < 4; k++) {
    q[k] = vf_test::uniform(-1.0, 1.0);
    n += q[k] * q[k];
  }
  for (int k = 0; k < 4; k++) q[k] /= std::sqrt(n);
}

void quat_mul(const double p[4], const double q[4], double out[4])
{
  out[0] = p[0] * q[0] - p[1] * q[1] - p[2] * q[2] - p[3] * q[3];
  out[1] = p[0] * q[1] + p[1] * q[0] + p[2] * q[3] - p[3] * q[2];
  out[2] = p[0] * q[2] - p[1] * q[3] + p[2] * q[0] + p[3] * q[1];
  out[3] = p[0] * q[3] + p[1] * q[2] - p[2] * q[1] + p[3] * q[0];
}

void check_geometry(const Fiber &f, bool planar)
{
  const FiberChains c = order_fibers(f.beads, f.bonds, {});
  CHECK(c.failure.code == RestError::NONE);
  CHECK(c.nchains == 1);
  const std::vector<RestRow> rows = rows_of(f);
  const int n = (int) f.beads.size();
  CHECK(rows[0].prev == 0 && rows[0].next == f.beads[1].tag);
  CHECK(rows[n - 1].next == 0 && rows[n - 1].prev == f.beads[n - 2].tag);
  double twist = 0.0;
  for (int b = 0; b < n; b++) {
    const RestRow &r = rows[b];
    if (b + 1 < n) {
      double d[3];
      sub3(f.beads[b + 1].x, f.beads[b].x, d);
      CHECK(r.next == f.beads[b + 1].tag);
      CHECK_REL(r.lnext, len3(d), 1e-15);
      CHECK_REL(r.dnext, f.beads[b].radius + f.beads[b + 1].radius, 1e-15);
      CHECK_REL(rows[b + 1].lprev, r.lnext, 1e-15);
      twist = std::max(twist, std::fabs(r.phi0));
    }
    if (b > 0 && b + 1 < n) {
      const double lam = r.lprev / (r.lprev + r.lnext);
      for (int k = 0; k < 3; k++) {
        const double w = f.beads[b].x[k] - ((1 - lam) * f.beads[b - 1].x[k] + lam * f.beads[b + 1].x[k]);
        CHECK_ABS(r.d0[k], w, 1e-14 * 1e-4);
      }
    }
    CHECK_ABS(len3(r.e3), 1.0, 1e-14);
    CHECK_ABS(len3(r.eta), 1.0, 1e-14);
    CHECK_ABS(dot3(r.e3, r.eta), 0.0, 1e-14);
  }
  if (planar) CHECK_ABS(twist, 0.0, 1e-13);
  else CHECK(twist > 1e-3);
}

// rest state of the fiber turned by q0 about the origin and moved by t, every bead orientation
// turned with it, against the original with random bead orientations
void check_invariance(Fiber f)
{
  for (auto &b : f.beads) random_unit_quat(b.quat);
  double q0[4];
  random_unit_quat(q0);
  const double t[3] = {3e-4, -2e-4, 7e-4};
  Fiber g = f;
  for (auto &b : g.beads) {
    double xr[3], q[4];
    quat_rotate(q0, b.x, xr);
    add3(xr, t, b.x);
    quat_mul(q0, b.quat, q);
    for (int k = 0; k < 4; k++) b.quat[k] = q[k];
  }
  const std::vector<RestRow> a = rows_of(f), b = rows_of(g);
  for (size_t k = 0; k < a.size(); k++) {
    CHECK(a[k].prev == b[k].prev && a[k].next == b[k].next);
    CHECK_CLOSE(b[k].lprev, a[k].lprev, 1e-12, 1e-4);
    CHECK_CLOSE(b[k].lnext, a[k].lnext, 1e-12, 1e-4);
    CHECK(b[k].dprev == a[k].dprev && b[k].dnext == a[k].dnext);
    CHECK_CLOSE(b[k].phi0, a[k].phi0, 1e-10, 1.0);
    for (int d = 0; d < 3; d++) {
      CHECK_CLOSE(b[k].d0[d], a[k].d0[d], 1e-10, 1e-4);
      CHECK_CLOSE(b[k].e3[d], a[k].e3[d], 1e-12, 1.0);
    }
  }
}

// beads and bonds shuffled, bond directions flipped, every bond twice; with a second fiber
void check_scrambled(const Fiber &f, const Fiber &other)
{
  std::vector<int> perm(f.beads.size() + other.beads.size());
  for (size_t k = 0; k < perm.size(); k++) perm[k] = (int) k;
  std::shuffle(perm.begin(), perm.end(), vf_test::rng());
  Fiber s;
  for (int k : perm)
    s.beads.push_back(k < (int) f.beads.size() ? f.beads[k] : other.beads[k - f.beads.size()]);
  std::vector<std::pair<int64_t, int64_t>> bonds;
  for (const Fiber *g : {&f, &other})
    for (size_t m = 0; m < g->bonds.size(); m += 2) {
      bonds.emplace_back(g->bonds[m], g->bonds[m + 1]);
      bonds.emplace_back(g->bonds[m + 1], g->bonds[m]);
    }
  std::shuffle(bonds.begin(), bonds.end(), vf_test::rng());
  for (auto &[p, q] : bonds) {
    s.bonds.push_back(p);
    s.bonds.push_back(q);
  }
  const FiberChains c = order_fibers(s.beads, s.bonds, {});
  CHECK(c.nchains == 2);
  const std::vector<RestRow> ref = rows_of(f), ref2 = rows_of(other), got = rows_of(s);
  for (size_t k = 0; k < perm.size(); k++) {
    const int b = perm[k];
    CHECK(same_bits(got[k], b < (int) f.beads.size() ? ref[b] : ref2[b - f.beads.size()]));
  }
}

void check_straight(const Fiber &f)
{
  const std::vector<RestRow> geo = rows_of(f), str = rows_of(f, true);
  for (size_t k = 0; k < geo.size(); k++) {
    RestRow g = geo[k];
    g.d0[0] = g.d0[1] = g.d0[2] = g.phi0 = 0.0;
    CHECK(same_bits(g, str[k]));
  }
}

// the crimped fiber across a periodic wall at x = 1e-3 (box length 1.05e-3): positions wrapped
// into the box, the minimum image restores the rods
void check_minimum_image(const Fiber &f)
{
  const double box = 1.05e-3;
  Fiber w = f;
  for (auto &b : w.beads) b.x[0] = std::fmod(b.x[0] + 0.5e-3, box);
  const MinimumImage mi = [box](double d[3]) {
    if (d[0] > box / 2) d[0] -= box;
    if (d[0] < -box / 2) d[0] += box;
  };
  const std::vector<RestRow> ref = rows_of(f), got = rows_of(w, false, mi);
  for (size_t k = 0; k < ref.size(); k++) {
    CHECK_CLOSE(got[k].lnext, ref[k].lnext, 1e-10, 1e-4);
    CHECK_CLOSE(got[k].phi0, ref[k].phi0, 1e-8, 1.0);
    for (int d = 0; d < 3; d++) CHECK_CLOSE(got[k].d0[d], ref[k].d0[d], 1e-8, 1e-4);
  }
}

void check_failure(const Fiber &f, RestError code, int64_t bead, int64_t a, int64_t b,
                   const std::string &text)
{
  const FiberChains c = order_fibers(f.beads, f.bonds, {});
  CHECK(c.failure.code == code);
  CHECK(c.failure.bead == bead && c.failure.a == a && c.failure.b == b);
  const std::string got = rest_error_text(c.failure, "fibers");
  if (!CHECK(got == text)) std::printf("  got: %s\n", got.c_str());
}

void check_failures()
{
  Fiber f = make_fiber(crimped());
  Fiber zero_radius = f;
  zero_radius.beads[4].radius = 0.0;
  check_failure(zero_radius, RestError::ZERO_RADIUS, 5, 0, 0,
                "bead 5 has zero radius: the bead diameter is the fiber diameter");
  Fiber loose = f;
  loose.bonds.resize(loose.bonds.size() - 2);    // bead 21 loses its rod
  check_failure(loose, RestError::NO_BOND, 21, 0, 0,
                "bead 21 has no bond to another bead of group fibers: each fiber must be a chain "
                "of bonded beads");
  Fiber branch = f;
  branch.bonds.insert(branch.bonds.end(), {5, 8});
  check_failure(branch, RestError::BRANCH, 5, 3, 0,
                "bead 5 has 3 bonded neighbours: a fiber is an unbranched chain");
  Fiber ring = f;
  ring.bonds.insert(ring.bonds.end(), {21, 1});
  check_failure(ring, RestError::RING, 1, 0, 0,
                "bead 1 belongs to a closed ring of bonds: a fiber needs two free ends");
  Fiber zero_rod = f;
  copy3(zero_rod.beads[6].x, zero_rod.beads[7].x);
  check_failure(zero_rod, RestError::ZERO_ROD, 7, 8, 0, "rod between beads 7 and 8 has zero length");
  Fiber fold = make_fiber({{0.0, 0.0, 0.0}, {1e-4, 0.0, 0.0}, {0.0, 0.0, 0.0}});
  check_failure(fold, RestError::FOLD, 2, 1, 3,
                "bead 2: its neighbours 1 and 3 coincide, so its tangent (their chord) is "
                "undefined: a fiber cannot fold back onto itself at one bead");
  // two problems: the first in the order of RestError, whatever the atom IDs, so that any
  // grouping of whole fibers finds the same first one
  Fiber both = branch;
  both.beads[8].radius = 0.0;
  check_failure(both, RestError::ZERO_RADIUS, 9, 0, 0,
                "bead 9 has zero radius: the bead diameter is the fiber diameter");
  Fiber two = fold;
  const Fiber rod = make_fiber({{0.0, 1.0, 0.0}, {0.0, 1.0, 0.0}}, 10);
  two.beads.insert(two.beads.end(), rod.beads.begin(), rod.beads.end());
  two.bonds.insert(two.bonds.end(), rod.bonds.begin(), rod.bonds.end());
  check_failure(two, RestError::ZERO_ROD, 10, 11, 0, "rod between beads 10 and 11 has zero length");
  // the rod to an atom that is not among the beads is no rod
  Fiber outside = f;
  outside.bonds.insert(outside.bonds.end(), {21, 99});
  CHECK(order_fibers(outside.beads, outside.bonds, {}).failure.code == RestError::NONE);
}

void check_rows_close(const RestRow &a, const RestRow &b)
{
  CHECK(a.prev == b.prev && a.next == b.next);
  for (double d : {a.lprev - b.lprev, a.lnext - b.lnext, a.dprev - b.dprev, a.dnext - b.dnext})
    CHECK_ABS(d, 0.0, 1e-12 * 1e-4);
  for (int k = 0; k < 3; k++) {
    CHECK_ABS(a.d0[k], b.d0[k], 1e-12 * 1e-4);
    CHECK_ABS(a.e3[k], b.e3[k], 1e-12);
    CHECK_ABS(a.eta[k], b.eta[k], 1e-12);
  }
  CHECK_ABS(a.phi0, b.phi0, 1e-12);
}

// the new end e (identity orientations) of a cut whose remaining rod goes to bead o
void check_new_end(const Fiber &f, const RestRow &r, int e, int o)
{
  double rod[3];
  sub3(f.beads[o].x, f.beads[e].x, rod);
  normalize3(rod);
  if (o < e) scale3(-1.0, rod, rod);    // the axis points along the chain
  for (int k = 0; k < 3; k++) {
    CHECK_ABS(r.e3[k], rod[k], 1e-12);
    CHECK(r.d0[k] == 0.0);
  }
  CHECK_ABS(dot3(r.e3, r.eta), 0.0, 1e-12);
  CHECK_REL(dot3(r.eta, r.eta), 1.0, 1e-12);
}

void check_cut(const Fiber &f, bool planar)
{
  const std::vector<RestRow> whole = rows_of(f);
  const int n = (int) f.beads.size();
  for (int k = 0; k + 1 < n; k++) {    // cut the rod k | k + 1
    std::vector<RestRow> rows = whole;
    cut_rod(rows[k], true);
    cut_rod(rows[k + 1], false);
    for (int b = 0; b < n; b++)
      if (b != k && b != k + 1) CHECK(same_bits(rows[b], whole[b]));
    if (k == 0) CHECK(same_bits(rows[0], RestRow{}));    // a lone bead
    else check_new_end(f, rows[k], k, k - 1);
    if (k + 2 == n) CHECK(same_bits(rows[k + 1], RestRow{}));
    else check_new_end(f, rows[k + 1], k + 1, k + 2);
    CHECK(rows[k].next == 0 && rows[k].lnext == 0.0 && rows[k].phi0 == 0.0);
    CHECK(rows[k + 1].prev == 0 && rows[k + 1].lprev == 0.0);
    if (!planar) continue;    // normals transported along another path: another gauge
    Fiber head, tail;
    for (int b = 0; b < n; b++) (b <= k ? head : tail).beads.push_back(f.beads[b]);
    for (size_t m = 0; m < f.bonds.size(); m += 2) {
      const int64_t a = f.bonds[m], b = f.bonds[m + 1];
      if (std::max(a, b) <= f.beads[k].tag) head.bonds.insert(head.bonds.end(), {a, b});
      if (std::min(a, b) > f.beads[k].tag) tail.bonds.insert(tail.bonds.end(), {a, b});
    }
    if (k > 0) {
      const std::vector<RestRow> fresh = rows_of(head);
      for (int b = 0; b <= k; b++) check_rows_close(rows[b], fresh[b]);
    }
    if (k + 2 < n) {
      const std::vector<RestRow> fresh = rows_of(tail);
      for (int b = k + 1; b < n; b++) check_rows_close(rows[b], fresh[b - k - 1]);
    }
  }
}

void check_link_fates()
{
  CHECK(link_fate(ROD_A | ROD_B | BOND) == LinkFate::INTACT);
  CHECK(link_fate(ROD_A | ROD_B) == LinkFate::BOND_DELETED);
  CHECK(link_fate(ROD_A | BOND) == LinkFate::B_GONE && link_fate(ROD_A) == LinkFate::B_GONE);
  CHECK(link_fate(ROD_B | BOND) == LinkFate::A_GONE && link_fate(ROD_B) == LinkFate::A_GONE);
  CHECK(link_fate(BOND) == LinkFate::NEW_BOND);
}

}    // namespace

int main()
{
  const Fiber fibers[] = {make_fiber(crimped()), make_fiber(three_beads()), make_fiber(hairpin()),
                          make_fiber(helix())};
  const bool planar[] = {true, true, true, false};
  {
    const std::vector<RestRow> r = rows_of(fibers[1]);    // unequal rods
    CHECK_REL(r[1].lprev, 1e-4, 1e-15);
    CHECK_REL(r[1].lnext, std::hypot(1e-4, 1.732e-4), 1e-15);
  }
  const Fiber second = make_fiber(helix(), 1000);
  for (int k = 0; k < 4; k++) {
    check_geometry(fibers[k], planar[k]);
    check_invariance(fibers[k]);
    check_scrambled(fibers[k], second);
    check_straight(fibers[k]);
  }
  // IDs that decrease along the geometry: the chain starts at the other geometric end
  Fiber reversed = make_fiber(crimped());
  for (auto &b : reversed.beads) b.tag = 100 - b.tag;
  for (auto &t : reversed.bonds) t = 100 - t;
  const std::vector<RestRow> rr = rows_of(reversed);
  CHECK(rr.back().prev == 0 && rr.back().next == 80 && rr.front().next == 0 && rr.front().prev == 98);
  check_minimum_image(fibers[0]);
  check_failures();
  for (int k = 0; k < 4; k++) check_cut(fibers[k], planar[k]);
  check_link_fates();
  return vf_test::finish("test_rest_state");
}
