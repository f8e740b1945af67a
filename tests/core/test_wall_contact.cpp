// Core unit tests of fix wall/mesh's contact bookkeeping (src_fix/core/wall_contact.*) and of
// the output convention of the wall laws:
//  - rod slots: a rod's slot is created (zeroed, partner set, step -1), found again, not
//    created without create, freed by rod_slots_end when not seen, and a third rod of a bead
//    with two in contact gets ROD_SLOTS_FULL (and, through rod_start, the adapter's error);
//  - hertz_wall_force and coulomb_force add their value into non-zero arrays: exactly the
//    value they give on zeroed arrays, added once (bit for bit);
//  - the tallies: counts, impulses (turned into the world frame when the wall turns), the
//    scalar and the restart layout read back (with the older layouts' defaults);
//  - a Hertz bead contact on a plane: bead_force adds the force of hertz_wall_force, counts
//    the contact once, caches it, and at a setup gives the cached force again; a contact that
//    the step does not resolve leaves its message, one below e_min stops with its message.
#include "check.h"
#include "impact.h"
#include "trimesh.h"
#include "vec3.h"
#include "wall_contact.h"
#include "wall_sweep.h"

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

using namespace vf;

namespace {

const double RAD = 1e-5, RHO = 1540.0;
const double MASS = 4.0 / 3.0 * PI * RAD * RAD * RAD * RHO;

// the messages the contact code raises
struct Messages : WallReport {
  std::vector<std::string> warnings, errors;
  void warning(const std::string &msg) override { warnings.push_back(msg); }
  void one(const std::string &msg) override { errors.push_back(msg); }
};

bool same_bits(double a, double b)
{
  return std::memcmp(&a, &b, sizeof(double)) == 0;
}

void test_rod_slots()
{
  double rows[ROD_SLOTS * ROD_CONTACT_ROW];
  for (double &r : rows) r = 7.0;    // stale values of a freed slot
  rows[RPART] = 0.0;
  rows[ROD_CONTACT_ROW + RPART] = 0.0;
  CHECK(rod_slot(rows, 12.0, false) == -1);
  const int a = rod_slot(rows, 12.0, true);
  CHECK(a == 0);
  CHECK(rows[RPART] == 12.0 && rows[RSTEP] == -1.0 && rows[RVIMP] == 0.0 && rows[RFX] == 0.0);
  CHECK(rod_slot(rows, 12.0, false) == 0);
  CHECK(rod_slot(rows, 12.0, true) == 0);    // found, not created again
  rows[RVIMP] = 3.0;
  CHECK(rod_slot(rows, 14.0, true) == 1);
  CHECK(rows[ROD_CONTACT_ROW + RPART] == 14.0);
  CHECK(rows[RVIMP] == 3.0);    // the first slot is kept
  CHECK(rod_slot(rows, 15.0, true) == ROD_SLOTS_FULL);
  CHECK(rod_slot(rows, 15.0, false) == -1);
  // a pass that saw only the second rod: the first contact is over
  const int seen[ROD_SLOTS] = {0, 1};
  rod_slots_end(rows, seen);
  CHECK(rows[RPART] == 0.0 && rows[RVIMP] == 0.0);
  CHECK(rows[ROD_CONTACT_ROW + RPART] == 14.0);
  CHECK(rod_slot(rows, 12.0, false) == -1);
  CHECK(rod_slot(rows, 15.0, true) == 0);    // the freed slot is taken

  // a full bead through rod_start: the adapter's error with the bead's ID
  WallContacts c;
  c.hertz = true;
  c.files = {"wall.stl"};
  c.init();
  double vimp = 0.0, row[BEAD_CONTACT_ROW];
  double z[3] = {0, 0, 0};
  const ContactBead bi{z, z, z, RAD, MASS, 5, &vimp, row, z, z, nullptr, 0.0, nullptr};
  const ContactBead bj{z, z, z, RAD, MASS, 99, &vimp, row, z, z, nullptr, 0.0, nullptr};
  Messages msg;
  c.rod_start(bi, bj, rows, MASS, RAD, 1.0, 1e-9, 0, "", msg);
  CHECK(msg.errors.size() == 1);
  CHECK(!msg.errors.empty() &&
        msg.errors[0] == "Fix wall/mesh: bead 5 handles more than 2 rods in Hertz contact at "
                         "once: a fiber is an unbranched chain");
}

// hertz_wall_force and coulomb_force add exactly their value into the caller's arrays
void test_accumulate()
{
  HertzDamping damping;
  const double estar = 1e10, delta = 2e-7, n[3] = {0.6, 0.0, 0.8};
  const double v[3] = {0.3, -0.2, -1.1}, w[3] = {2e3, -1e3, 5e2};
  const double I = 0.4 * MASS * RAD * RAD;
  double F0[3] = {0, 0, 0}, T0[3] = {0, 0, 0};
  hertz_wall_force(damping, estar, 0.3, RAD, MASS, I, n, delta, v, w, 1.5, 0.8, 1e-9, F0, T0);
  CHECK(len3(F0) > 0.0 && len3(T0) > 0.0);
  const double base[3] = {1.25e-3, -3.5e-4, 7.0e-2};
  double F[3], T[3];
  copy3(base, F);
  copy3(base, T);
  hertz_wall_force(damping, estar, 0.3, RAD, MASS, I, n, delta, v, w, 1.5, 0.8, 1e-9, F, T);
  for (int k = 0; k < 3; k++) {
    CHECK(same_bits(F[k], base[k] + F0[k]));
    CHECK(same_bits(T[k], base[k] + T0[k]));
  }

  const double ut[3] = {3e-3, -4e-3, 1e-3}, slip = len3(ut), kt = 1e10, dt = 1e-9;
  for (double Fn : {1e-4, 1.0}) {    // below the cap and capped
    double Ft0[3] = {0, 0, 0}, Ft[3];
    coulomb_force(Fn, 0.3, slip, ut, kt, dt, Ft0);
    CHECK(len3(Ft0) > 0.0);
    copy3(base, Ft);
    coulomb_force(Fn, 0.3, slip, ut, kt, dt, Ft);
    for (int k = 0; k < 3; k++) CHECK(same_bits(Ft[k], base[k] + Ft0[k]));
  }
  double Ft[3];
  copy3(base, Ft);
  coulomb_force(1.0, 0.3, 0.0, ut, kt, dt, Ft);    // no slip: nothing added
  for (int k = 0; k < 3; k++) CHECK(same_bits(Ft[k], base[k]));
}

void test_tallies()
{
  WallContacts c;
  c.files = {"a.stl", "b.stl"};
  c.init();
  CHECK(c.ntally() == 9);
  c.count(1);
  c.count_rod(0);
  const double J[3] = {1.0, 2.0, 3.0};
  c.impulse(1, J, nullptr);
  CHECK(c.tally[4] == 1.0 && c.tally[0] == 1.0 && c.tally[8] == 1.0);
  CHECK(c.tally[5] == -1.0 && c.tally[6] == -2.0 && c.tally[7] == -3.0);
  // a turning wall: the impulse into the world frame (a quarter turn about z)
  const double R[3][3] = {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}};
  c.impulse(0, J, R);
  CHECK_ABS(c.tally[1], 2.0, 1e-15);
  CHECK_ABS(c.tally[2], -1.0, 1e-15);
  CHECK_ABS(c.tally[3], -3.0, 1e-15);
  c.sum = c.tally;
  CHECK(c.scalar() == 2.0);
  const WallMotion fixed;
  CHECK(c.motion_value(9, 2.5, fixed) == 2.5);
  CHECK(c.motion_value(10, 2.5, fixed) == 0.0);

  // restart layout: written and read back
  const std::vector<double> list = c.restart_values(40, 2.5);
  CHECK(list.size() == 2 + 9 + 1);
  CHECK(list[0] == -2.0 && list[1] == -41.0 && list.back() == 2.5);
  WallContacts d;
  d.files = c.files;
  d.init();
  const char *buf = (const char *) list.data();
  const WallContacts::RestartHead h = d.restart_head(buf);
  CHECK(h.nwall == 2 && h.ntri == 40 && h.rodcount && h.timed);
  CHECK(d.restart_walls(h, "w").empty());
  CHECK(d.restart_triangles(h, "w", 40).empty());
  CHECK(d.restart_triangles(h, "w", 38) ==
        "Fix wall/mesh w: the walls had 40 triangles when the restart file was written, now 38");
  double t = 0.0;
  d.restart_read(buf, h, true, t);
  CHECK(t == 2.5);
  for (int k = 0; k < 9; k++) CHECK(d.tally[k] == c.sum[k]);
  d.restart_read(buf, h, false, t);    // the other ranks start from zero
  for (int k = 0; k < 9; k++) CHECK(d.tally[k] == 0.0);
  // an older layout: no rod count, no wall time
  std::vector<double> old{2.0, 40.0, 1, 2, 3, 4, 5, 6, 7, 8};
  const WallContacts::RestartHead ho = d.restart_head((const char *) old.data());
  CHECK(ho.nwall == 2 && ho.ntri == 40 && !ho.rodcount && !ho.timed);
  d.restart_read((const char *) old.data(), ho, true, t);
  CHECK(t == 0.0 && d.tally[7] == 8.0 && d.tally[8] == 0.0);
  WallContacts e;
  e.files = {"a.stl"};
  e.init();
  CHECK(e.restart_walls(h, "w") ==
        "Fix wall/mesh w: the restart file holds the tallies of 2 walls, the fix has 1: give the "
        "same STL files in the same order");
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

void test_bead_force()
{
  const double L = 1e-3;
  const double a[3] = {-L, -L, 0}, b[3] = {L, -L, 0}, c3[3] = {L, L, 0}, d[3] = {-L, L, 0};
  WallSweep ws;
  ws.set_mesh({tri(a, b, c3), tri(a, c3, d)});
  ws.build_index(RAD);
  WallContacts c;
  c.hertz = true;
  c.files = {"plate.stl"};
  c.init();
  double x[3] = {0.0, 0.0, 0.99 * RAD}, v[3] = {0.1, 0.0, -2.0}, w[3] = {0.0, 0.0, 0.0};
  double f[3] = {1e-6, 2e-6, 3e-6}, tq[3] = {4e-12, 5e-12, 6e-12};
  double vimp = 0.0, row[BEAD_CONTACT_ROW];
  row[CSTEP] = -1.0;
  const ContactBead bead{x, v, w, RAD, MASS, 1, &vimp, row, f, tq, nullptr, 0.0, nullptr};
  Messages msg;
  const double dt = 1e-10;
  c.bead_force(ws, bead, false, 7.0, dt, nullptr, msg);
  double n[3], delta;
  int k0;
  CHECK(ws.bead_contact(x, RAD, n, delta, k0));
  CHECK(vimp == -dot3(v, n));    // the contact starts at its normal speed
  CHECK_REL(vimp, 2.0, 1e-15);
  CHECK(c.tally[0] == 1.0);
  CHECK(msg.errors.empty() && msg.warnings.empty() && c.hertz_error.empty());
  double F[3] = {0, 0, 0}, T[3] = {0, 0, 0};
  hertz_wall_force(*c.damping, c.estar, c.mat.friction, RAD, MASS, 0.4 * MASS * RAD * RAD, n,
                   delta, v, w, vimp, c.yield_velocity(RAD, MASS), dt, F, T);
  const double f0[3] = {1e-6, 2e-6, 3e-6}, t0[3] = {4e-12, 5e-12, 6e-12};
  for (int k = 0; k < 3; k++) {
    CHECK(same_bits(f[k], f0[k] + F[k]));
    CHECK(same_bits(tq[k], t0[k] + T[k]));
    CHECK(same_bits(row[CFX + k], F[k]));
    CHECK(c.tally[1 + k] == -F[k] * dt);
  }
  CHECK(row[CSTEP] == 7.0);
  // a setup at the same step and position: the cached force again, nothing tallied
  copy3(f0, f);
  copy3(t0, tq);
  c.bead_force(ws, bead, true, 7.0, dt, nullptr, msg);
  for (int k = 0; k < 3; k++) CHECK(same_bits(f[k], f0[k] + F[k]));
  CHECK(c.tally[0] == 1.0);
  // the contact ends when the bead leaves
  x[2] = 1.5 * RAD;
  c.bead_force(ws, bead, false, 8.0, dt, nullptr, msg);
  CHECK(vimp == 0.0 && row[CSTEP] == -1.0);
  // a new contact the step does not resolve: its message waits for the adapter
  x[2] = 0.99 * RAD;
  c.bead_force(ws, bead, false, 9.0, 1e-6, nullptr, msg);
  CHECK(c.hertz_error.find("Fix wall/mesh: bead 1 hits wall plate.stl at 2 m/s: its Hertz "
                           "contact lasts ") == 0);
  CHECK(c.hertz_error.find("model hertz needs 20 steps per contact: use timestep ") !=
        std::string::npos);
  // an impact far above the yield velocity: e_n below what model hertz represents
  vimp = 0.0;
  v[2] = -1e7;
  c.bead_force(ws, bead, false, 10.0, dt, nullptr, msg);
  CHECK(msg.errors.size() == 1);
  CHECK(!msg.errors.empty() &&
        msg.errors[0].find("Fix wall/mesh: bead 1 at 1e+07 m/s against wall plate.stl: e_n = ") ==
            0);
}

}    // namespace

int main()
{
  test_rod_slots();
  test_accumulate();
  test_tallies();
  test_bead_force();
  return vf_test::finish("test_wall_contact");
}
