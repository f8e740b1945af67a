// Core unit tests of fix wall/mesh's passes over its beads (src_fix/core/wall_pass.*):
//  - the pass selection of the rod passes (rod_in_pass): which rods run in which of the four
//    passes, by colour, near and changed beads;
//  - the rod list (rod_list): colour from the lower ID, near from the cached rod clearance; a
//    kept list (no partner lookup; beads out of the group leave the passes) and its key;
//  - the rod passes (rod_contacts) with a recording engine: no rod near: one forward comm and
//    no pass; rods near without impacts: the first round only; the changes of one touching rod
//    (back to the touch, the rest of the leg) and of two (the bead stays at its leg's start),
//    applied once, and the second round;
//  - post_integrate's sweeps (sweep_beads): a free step takes the fast path bit for bit (the
//    end from the step's start, the travel, the leg);
//  - the start scans: the bead of lowest ID overlapping or behind a wall (not one in a hertz
//    contact), a rod across an edge, and their messages; Tags of 32- and 64-bit IDs.
#include "check.h"
#include "trimesh.h"
#include "vec3.h"
#include "wall_pass.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

using namespace vf;

namespace {

const double RAD = 1e-5, RHO = 1540.0, L = 1e-3;
const double MASS = 4.0 / 3.0 * PI * RAD * RAD * RAD * RHO;

struct Messages : WallReport {
  std::vector<std::string> warnings, errors;
  void warning(const std::string &msg) override { warnings.push_back(msg); }
  void one(const std::string &msg) override { errors.push_back(msg); }
};

bool same_bits(double a, double b)
{
  return std::memcmp(&a, &b, sizeof(double)) == 0;
}

Triangle tri(const double a[3], const double b[3], const double c[3])
{
  Triangle t{};
  copy3(a, t.v[0]);
  copy3(b, t.v[1]);
  copy3(c, t.v[2]);
  double e1[3], e2[3];
  sub3(b, a, e1);
  sub3(c, a, e2);
  cross3(e1, e2, t.n);
  normalize3(t.n);
  t.wall = 0;
  return t;
}

// a square plate z = 0 of side 2L, normal +z, its outer edges rod edges
void plate(WallSweep &ws)
{
  const double a[3] = {-L, -L, 0}, b[3] = {L, -L, 0}, c[3] = {L, L, 0}, d[3] = {-L, L, 0};
  ws.set_mesh({tri(a, b, c), tri(a, c, d)});
  ws.build_index(RAD);
}

// n beads with the arrays of an adapter (IDs 4, 5, ...; bead k bonded to bead k + 1)
struct Beads {
  int n;
  std::vector<double> xs, vs, ws, fs, ts, legs, chs, crs, cds, rcs, rss;
  std::vector<double *> x, v, w, f, t, xleg, change, cref, cdist, rodclear, rodstate;
  std::vector<int *> clist;
  std::vector<int> cls, ccount, mask, num_bond, tag;
  std::vector<double> radius, rmass, vimpact, travel, legtau, rodmoved;
  std::vector<std::vector<double>> contact;
  std::vector<double *> contactp;

  explicit Beads(int nb) : n(nb)
  {
    auto rows = [&](std::vector<double> &s, std::vector<double *> &p, int w) {
      s.assign((std::size_t) n * w, 0.0);
      p.resize(n);
      for (int i = 0; i < n; i++) p[i] = &s[(std::size_t) i * w];
    };
    rows(xs, x, 3);
    rows(vs, v, 3);
    rows(ws, w, 3);
    rows(fs, f, 3);
    rows(ts, t, 3);
    rows(legs, xleg, 3);
    rows(chs, change, ROD_CHANGE_ROW);
    rows(crs, cref, 3);
    rows(cds, cdist, BeadCache::KMAX);
    rows(rcs, rodclear, ROD_CLEAR_SLOTS * WallSweep::ROD_CLEAR);
    rows(rss, rodstate, ROD_SLOTS * ROD_CONTACT_ROW);
    cls.assign((std::size_t) n * BeadCache::KMAX, 0);
    clist.resize(n);
    for (int i = 0; i < n; i++) clist[i] = &cls[(std::size_t) i * BeadCache::KMAX];
    ccount.assign(n, -1);
    mask.assign(n, 1);
    num_bond.assign(n, 1);
    num_bond[n - 1] = 0;
    for (int i = 0; i < n; i++) tag.push_back(4 + i);
    radius.assign(n, RAD);
    rmass.assign(n, MASS);
    vimpact.assign(n, 0.0);
    travel.assign(n, 0.0);
    legtau.assign(n, 0.0);
    rodmoved.assign(n, 0.0);
    contact.assign(n, std::vector<double>(BEAD_CONTACT_ROW, 0.0));
    for (auto &r : contact) {
      r[CSTEP] = -1.0;
      contactp.push_back(r.data());
    }
  }
  WallAtoms atoms()
  {
    return {{x.data(), v.data(), w.data(), f.data(), t.data(), radius.data(), rmass.data(),
             vimpact.data(), contactp.data(), xleg.data(), legtau.data(), change.data()},
            tag.data(), mask.data(), 1, n, n, num_bond.data(), travel.data(), ccount.data(),
            clist.data(), cdist.data(), cref.data(), rodclear.data(), rodstate.data(),
            rodmoved.data(), nullptr};
  }
};

// one rank: forward and reverse comm do nothing but count; reverse may add a ghost's changes
struct Engine : WallEngine {
  int nforward = 0, nreverse = 0, nmax = 0;
  std::vector<double> inject0;    // added into bead 0's changes at the first reverse (another
  std::vector<double> inject1;    // rank's rod impacts); into bead 1's
  double **change = nullptr;
  // another rank has changes to send: its touch shows in the maximum over the ranks
  int remote() const { return nreverse == 0 && change && (!inject0.empty() || !inject1.empty()); }
  void forward() override { nforward++; }
  void reverse() override
  {
    if (nreverse == 0 && change) {
      for (int k = 0; k < (int) inject0.size(); k++) change[0][k] += inject0[k];
      for (int k = 0; k < (int) inject1.size(); k++) change[1][k] += inject1[k];
    }
    nreverse++;
  }
  int max_all(int n) override
  {
    nmax++;
    return std::max(n, remote());
  }
  int npartner = 0;
  int partner(int i, int m) override
  {
    npartner++;
    return m == 0 ? i + 1 : -1;
  }
};

void test_pass_selection()
{
  const double moved[4] = {0.0, 1.0, 0.0, 0.0};
  auto passes = [&](const HandledRod &r) {
    int bits = 0;
    for (int p = 0; p < 4; p++)
      if (rod_in_pass(r, p, moved)) bits |= 1 << p;
    return bits;
  };
  CHECK(passes({2, 3, 0, 0, 1}) == 0x1);    // colour 0, near, unchanged: pass 0 only
  CHECK(passes({2, 3, 0, 1, 1}) == 0x2);    // colour 1: pass 1
  CHECK(passes({2, 3, 0, 0, 0}) == 0x0);    // far, unchanged: none
  CHECK(passes({0, 1, 0, 0, 0}) == 0x5);    // a changed bead: its colour in both rounds
  CHECK(passes({1, 2, 0, 1, 1}) == 0xa);
}

WallPass make_pass(WallContacts &c, WallSweep &ws, const WallMotion &m, double (*R)[3],
                   Messages &msg, Beads &b, bool usecache)
{
  return {c, ws, m, R, 0.0, 1e-7, true, usecache, msg, b.atoms()};
}

void test_rod_list()
{
  WallSweep ws;
  plate(ws);
  WallContacts c;
  c.files = {"plate.stl"};
  c.init();
  WallMotion motion;
  double R[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  Messages msg;
  Beads b(3);
  for (int i = 0; i < 3; i++) {
    b.x[i][0] = 3 * RAD * i;
    b.x[i][2] = 50 * RAD;
    copy3(b.x[i], b.xleg[i]);
  }
  WallPass p = make_pass(c, ws, motion, R, msg, b, true);
  p.begin_run(RAD);
  CHECK(ws.skin == 2 * RAD);
  Engine e;
  std::vector<HandledRod> list;
  CHECK(!p.rod_list(e, list));    // far above the plate
  CHECK(list.size() == 2);
  if (list.size() == 2) {
    CHECK(list[0].i == 0 && list[0].j == 1 && list[0].m == 0 && list[0].colour == 0);
    CHECK(list[1].i == 1 && list[1].j == 2 && list[1].colour == 1);
    CHECK(list[0].near == 0 && list[1].near == 0);
  }
  // no rod near: one forward comm, no pass
  p.rod_contacts(e, list);
  CHECK(e.nforward == 1 && e.nreverse == 0 && e.nmax == 1);
  // the last rod across the plate's edge x = L, just above it: near
  b.x[1][0] = L - RAD;
  b.x[2][0] = L + RAD;
  b.x[1][2] = b.x[2][2] = 0.5 * RAD;
  copy3(b.x[1], b.xleg[1]);
  copy3(b.x[2], b.xleg[2]);
  b.travel[1] = b.travel[2] = 1.0;    // moved far: the clearances are rebuilt
  CHECK(p.rod_list(e, list));
  CHECK(list.size() == 2 && list[1].near == 1);
  // the list kept (no neighbour build since): no partner lookup, near asked again; a bead that
  // left the group takes its rods out of the passes (colour -1, not near), back when it returns
  const int looked = e.npartner;
  CHECK(p.rod_list(e, list, false));
  CHECK(e.npartner == looked && list.size() == 2 && list[1].near == 1 && list[1].colour == 1);
  b.mask[2] = 0;
  CHECK(!p.rod_list(e, list, false));
  CHECK(list[1].colour == -1 && list[1].near == 0 && list[0].colour == 0);
  b.mask[2] = 1;
  CHECK(p.rod_list(e, list, false));
  CHECK(list[1].colour == 1 && list[1].near == 1 && e.npartner == looked);
  // the key of a kept list: changed by a neighbour build, the bonds or the atom counts
  LocalIndexKey key;
  CHECK(key.changed({5, 10, 100, 120}));
  CHECK(!key.changed({5, 10, 100, 120}));
  CHECK(key.changed({6, 10, 100, 120}) && key.changed({6, 9, 100, 120}));
  CHECK(key.changed({6, 9, 99, 120}) && key.changed({6, 9, 99, 121}));
  key.reset();
  CHECK(key.changed({6, 9, 99, 121}));
  // the bond slot beyond the cached ones and the cache off: never far
  WallPass q = make_pass(c, ws, motion, R, msg, b, false);
  CHECK(!q.rod_far(0, 0, 1, RAD));
  CHECK(!p.rod_far(0, ROD_CLEAR_SLOTS, 1, RAD));
  // clear_bead_caches empties the bead's list and its rods' clearances
  b.rodclear[0][WallSweep::RCTAG] = 5.0;
  b.rodclear[0][WallSweep::ROD_CLEAR + WallSweep::RCTAG] = 6.0;
  b.ccount[0] = 3;
  clear_bead_caches(b.ccount[0], b.rodclear[0]);
  CHECK(b.ccount[0] == -1 && b.rodclear[0][WallSweep::RCTAG] == 0.0 &&
        b.rodclear[0][WallSweep::ROD_CLEAR + WallSweep::RCTAG] == 0.0);
}

void test_rod_passes()
{
  WallSweep ws;
  plate(ws);
  WallContacts c;
  c.files = {"plate.stl"};
  c.init();
  WallMotion motion;
  double R[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  Messages msg;
  const double dt = 1e-7;
  auto scene = [&](Beads &b) {
    for (int i = 0; i < 3; i++) {
      b.x[i][0] = 3 * RAD * i;
      b.x[i][2] = 50 * RAD;
      b.v[i][0] = 0.5;
      b.v[i][2] = -0.2 * i;
      copy3(b.x[i], b.xleg[i]);
      b.x[i][0] += dt * b.v[i][0];
      b.x[i][2] += dt * b.v[i][2];
      b.legtau[i] = 1.0;
    }
  };
  std::vector<HandledRod> list;
  {
    // the rods near (cache off) without impacts: the first round only, and no touch anywhere:
    // a reduction per pass instead of the reverse and the next forward communication
    Beads b(3);
    scene(b);
    WallPass p = make_pass(c, ws, motion, R, msg, b, false);
    p.begin_run(RAD);
    Engine e;
    p.rod_contacts(e, list);
    CHECK(e.nforward == 1 && e.nreverse == 0 && e.nmax == 4);
    CHECK(b.rodmoved[0] == 0.0 && b.rodmoved[1] == 0.0 && b.rodmoved[2] == 0.0);
  }
  // the changes of the first pass: bead 0 touched by one rod, bead 1 by two
  Beads b(3);
  scene(b);
  WallPass p = make_pass(c, ws, motion, R, msg, b, false);
  p.begin_run(RAD);
  Engine e;
  e.change = b.change.data();
  e.inject0.assign(ROD_CHANGE_ROW, 0.0);
  e.inject0[DPX] = 1e-8;
  e.inject0[DPZ] = -2e-8;
  e.inject0[DVX] = -0.25;
  e.inject0[DWY] = 100.0;
  e.inject0[DTAU] = 0.5;
  e.inject0[DCOUNT] = 1.0;
  e.inject1.assign(ROD_CHANGE_ROW, 0.0);
  e.inject1[DVZ] = 0.125;
  e.inject1[DTAU] = 0.3;
  e.inject1[DCOUNT] = 2.0;
  double v0[3], v1[3], w0[3], leg0[3], leg1[3];
  copy3(b.v[0], v0);
  copy3(b.v[1], v1);
  copy3(b.w[0], w0);
  copy3(b.xleg[0], leg0);
  copy3(b.xleg[1], leg1);
  double x2[3];
  copy3(b.x[2], x2);
  p.rod_contacts(e, list);
  // both rounds ran: the other rank's touch in pass 0 is summed (one reverse) and passed on to
  // pass 1 (one forward); no later pass touched, so none of them communicates
  CHECK(e.nforward == 2 && e.nreverse == 1 && e.nmax == 6);
  CHECK(b.rodmoved[0] == 1.0 && b.rodmoved[1] == 1.0 && b.rodmoved[2] == 0.0);
  // one rod: the changes added once, the rest of the leg from the touch
  for (int k = 0; k < 3; k++) {
    CHECK(same_bits(b.v[0][k], v0[k] + e.inject0[DVX + k]));
    CHECK(same_bits(b.w[0][k], w0[k] + e.inject0[DWX + k]));
    CHECK(same_bits(b.xleg[0][k], leg0[k] + e.inject0[DPX + k]));
    CHECK_ABS(b.x[0][k], b.xleg[0][k] + 0.5 * dt * b.v[0][k], 1e-18);
  }
  CHECK(b.legtau[0] == 0.5);
  // two rods of one colour (IDs not in fiber order): velocity changed, it stays at its start
  for (int k = 0; k < 3; k++) {
    CHECK(same_bits(b.v[1][k], v1[k] + e.inject1[DVX + k]));
    CHECK(same_bits(b.xleg[1][k], leg1[k]));
    CHECK_ABS(b.x[1][k], leg1[k], 1e-18);
  }
  CHECK(b.legtau[1] == 0.0);
  // an untouched bead keeps its step
  for (int k = 0; k < 3; k++) CHECK(same_bits(b.x[2][k], x2[k]));
  CHECK(msg.errors.empty() && c.tally[0] == 0.0);
}

void test_sweep_beads()
{
  WallSweep ws;
  plate(ws);
  WallContacts c;
  c.files = {"plate.stl"};
  c.init();
  WallMotion motion;
  double R[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  Messages msg;
  Beads b(2);
  b.mask[1] = 0;    // not in the group: not moved back
  const double dt = 1e-7;
  for (int i = 0; i < 2; i++) {
    b.x[i][2] = 20 * RAD;
    b.v[i][0] = 1.0;
    b.v[i][2] = -3.0;
  }
  WallPass p = make_pass(c, ws, motion, R, msg, b, true);
  p.begin_run(RAD);
  const double x1[3] = {b.x[1][0], b.x[1][1], b.x[1][2]};
  b.rodmoved[0] = 1.0;
  p.sweep_beads();    // the first step sweeps and builds the bead's list
  CHECK(b.ccount[0] >= 0);
  CHECK(b.rodmoved[0] == 0.0);
  CHECK(b.legtau[0] == 1.0);
  CHECK(b.x[1][0] == x1[0] && b.x[1][2] == x1[2] && b.travel[1] == 0.0);
  // the second: the fast path, the end from the step's start as the sweep has it
  double p0[3], d[3], x[3];
  copy3(b.x[0], x);
  scale3(dt, b.v[0], d);
  sub3(x, d, p0);
  const double t0 = b.travel[0];
  p.sweep_beads();
  for (int k = 0; k < 3; k++) {
    CHECK(same_bits(b.x[0][k], p0[k] + d[k]));
    CHECK(same_bits(b.xleg[0][k], p0[k]));
  }
  CHECK(same_bits(b.travel[0], t0 + std::sqrt(dot3(d, d))));
  CHECK(b.legtau[0] == 1.0);
  CHECK(c.tally[0] == 0.0);
}

void test_start_scans()
{
  WallSweep ws;
  plate(ws);
  WallContacts c;
  c.files = {"plate.stl"};
  c.init();
  WallMotion motion;
  double R[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  Messages msg;
  Beads b(3);
  for (int i = 0; i < 3; i++) b.x[i][2] = 50 * RAD;
  b.x[1][2] = 0.5 * RAD;     // ID 5 overlaps the plate
  b.x[2][2] = -0.5 * RAD;    // ID 6 also
  WallPass p = make_pass(c, ws, motion, R, msg, b, true);
  StartBad bad = p.bead_start_scan(RAD);
  CHECK(bad.tag == 5.0);
  CHECK(bad.info[2] == 0.5 * RAD && bad.info[4] == RAD);
  CHECK(std::lround(bad.info[5]) % 10 == 1);
  const std::string m = bead_start_message(c, bad.tag, bad.info);
  CHECK(m == bead_start_error(1, 5, bad.info, "plate.stl", bad.info[3], RAD));
  CHECK(m.find("plate.stl") != std::string::npos);
  b.vimpact[1] = 1.0;    // in a hertz contact: not checked
  bad = p.bead_start_scan(RAD);
  CHECK(bad.tag == 6.0);
  b.vimpact[2] = 1.0;
  CHECK(p.bead_start_scan(RAD).tag == 1e300);

  // a rod across the plate's edge x = L
  for (int i = 0; i < 3; i++) b.x[i][2] = 50 * RAD;
  b.x[1][0] = L - 2 * RAD;
  b.x[2][0] = L + 2 * RAD;
  b.x[1][2] = b.x[2][2] = 0.2 * RAD;
  bad = p.rod_start_scan([](int i, int m) { return m == 0 ? i + 1 : -1; });
  CHECK(bad.tag == 5.0 && bad.info[0] == 6.0 && bad.info[2] == RAD && bad.info[3] == 0.0);
  CHECK(rod_start_message(c, bad.tag, bad.info) ==
        rod_start_error(5, 6, "plate.stl", bad.info[1], RAD));
  b.mask[2] = 0;    // its other bead not in the group: no rod
  CHECK(p.rod_start_scan([](int i, int m) { return m == 0 ? i + 1 : -1; }).tag == 1e300);
}

void test_tags()
{
  const int t32[2] = {7, 8};
  const std::int64_t t64[2] = {7, (std::int64_t) 1 << 40};
  const Tags a(t32), b(t64);
  CHECK(a[1] == 8 && b[0] == 7 && b[1] == (long long) 1 << 40);
}

}    // namespace

int main()
{
  test_pass_selection();
  test_rod_list();
  test_rod_passes();
  test_sweep_beads();
  test_start_scans();
  test_tags();
  return vf_test::finish("test_wall_pass");
}
