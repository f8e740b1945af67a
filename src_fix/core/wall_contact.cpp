// Contact bookkeeping of fix wall/mesh (wall_contact.h): tallies, contact states, the Hertz
// contact start checks (seed section 2.2 with the restitution law of docs/fix_wall_mesh.md),
// the Hertz bead and rod forces and the rod impact of a sweep.
#include "wall_contact.h"

#include "vec3.h"

#include <cmath>
#include <cstdio>
#include <cstring>

namespace vf {

std::string gnum(double v, int digits)
{
  char buf[64];
  snprintf(buf, sizeof(buf), "%.*g", digits, v);
  return buf;
}

namespace {
std::string id(long long tag)
{
  return std::to_string(tag);
}
std::string rod_name(long long a, long long b)
{
  return "Fix wall/mesh: the rod " + id(a) + "-" + id(b);
}
std::string slots_full(long long tag)
{
  return "Fix wall/mesh: bead " + id(tag) + " handles more than " + id(ROD_SLOTS) +
      " rods in Hertz contact at once: a fiber is an unbranched chain";
}
// the step check's message after "... hits wall W at V m/s<where>"
std::string coarse_tail(const HertzStart &h, double dt)
{
  return ": its Hertz contact lasts " + gnum(h.tc, 3) + " s, " + gnum(h.tc / dt, 3) +
      " time steps of " + gnum(dt, 3) + " s; model hertz needs " + std::to_string(HERTZ_STEPS) +
      " steps per contact: use timestep " + gnum(h.need, 3) + " s or smaller (or model impulse)";
}
std::string below_tail(const HertzStart &h, const HertzDamping &damping)
{
  return ": e_n = " + gnum(h.en, 4) + " is below the smallest restitution model hertz " +
      "represents (" + gnum(damping.emin(), 4) + "): use model impulse";
}
}    // namespace

/* ---------------------------------------------------------------------- */

int rod_slot(double *rows, double tj, bool create)
{
  for (int k = 0; k < ROD_SLOTS; k++)
    if (rows[k * ROD_CONTACT_ROW + RPART] == tj) return k;
  if (!create) return -1;
  for (int k = 0; k < ROD_SLOTS; k++)
    if (rows[k * ROD_CONTACT_ROW + RPART] == 0.0) {
      double *rs = &rows[k * ROD_CONTACT_ROW];
      for (int c = 0; c < ROD_CONTACT_ROW; c++) rs[c] = 0.0;
      rs[RPART] = tj;
      rs[RSTEP] = -1.0;
      return k;
    }
  return ROD_SLOTS_FULL;
}

void rod_slots_end(double *rows, const int seen[ROD_SLOTS])
{
  for (int k = 0; k < ROD_SLOTS; k++)
    if (!seen[k]) rows[k * ROD_CONTACT_ROW + RPART] = rows[k * ROD_CONTACT_ROW + RVIMP] = 0.0;
}

bool rod_changes(const double *d, const double xleg[3], double v[3], double w[3], double p0[3],
                 double &tau)
{
  if (d[DCOUNT] == 0.0) return false;
  for (int k = 0; k < 3; k++) {
    v[k] += d[DVX + k];
    w[k] += d[DWX + k];
  }
  tau = d[DTAU];
  if (d[DCOUNT] == 1.0) {
    for (int k = 0; k < 3; k++) p0[k] = xleg[k] + d[DPX + k];
  } else {
    copy3(xleg, p0);
    tau = 0.0;
  }
  return true;
}

/* ---------------------------------------------------------------------- */

void WallContacts::init()
{
  estar = equivalent_modulus(mat);
  vy_sphere = yield_velocity_sphere(mat.yield, estar, mat.rho);
  if (hertz) damping = std::make_unique<HertzDamping>();
  tally.assign(4 * files.size() + 1, 0.0);
  sum.assign(4 * files.size() + 1, 0.0);
}

void WallContacts::impulse(int wall, const double J[3], const double (*R)[3])
{
  double *tw = &tally[4 * wall];
  if (R) {
    double Jw[3];
    rotate_vector(R, J, Jw);
    for (int k = 0; k < 3; k++) tw[1 + k] -= Jw[k];
    return;
  }
  for (int k = 0; k < 3; k++) tw[1 + k] -= J[k];
}

double WallContacts::scalar() const
{
  double s = 0.0;
  for (std::size_t w = 0; w < files.size(); w++) s += sum[4 * w];
  return s;
}

double WallContacts::motion_value(int n, double wall_time, const WallMotion &m) const
{
  if (n == ntally()) return wall_time;
  return m.rotating() ? 2.0 * PI * wall_time / m.period() : len3(m.velocity()) * wall_time;
}

std::vector<double> WallContacts::restart_values(std::size_t ntri, double wall_time) const
{
  std::vector<double> list{-(double) files.size(), -(double) ntri - 1.0};
  list.insert(list.end(), sum.begin(), sum.end());
  list.push_back(wall_time);
  return list;
}

WallContacts::RestartHead WallContacts::restart_head(const char *buf) const
{
  double head[RESTART_HEAD];
  memcpy(head, buf, sizeof(head));
  RestartHead h;
  h.rodcount = head[0] < 0.0;
  h.nwall = (int) std::fabs(head[0]);
  h.timed = head[1] < 0.0;
  h.ntri = h.timed ? (long long) (-head[1] - 1.0) : (long long) head[1];
  return h;
}

std::string WallContacts::restart_walls(const RestartHead &h, const std::string &fix) const
{
  if (h.nwall == (int) files.size()) return "";
  return "Fix wall/mesh " + fix + ": the restart file holds the tallies of " + id(h.nwall) +
      " walls, the fix has " + id((long long) files.size()) +
      ": give the same STL files in the same order";
}

std::string WallContacts::restart_triangles(const RestartHead &h, const std::string &fix,
                                            std::size_t ntri) const
{
  if (h.ntri == (long long) ntri) return "";
  return "Fix wall/mesh " + fix + ": the walls had " + id(h.ntri) +
      " triangles when the restart file was written, now " + id((long long) ntri);
}

void WallContacts::restart_read(const char *buf, const RestartHead &h, bool rank0,
                                double &wall_time)
{
  const std::size_t head = RESTART_HEAD * sizeof(double);
  std::fill(tally.begin(), tally.end(), 0.0);
  if (rank0)
    memcpy(tally.data(), buf + head, (h.rodcount ? tally.size() : tally.size() - 1) * sizeof(double));
  // the wall continues its motion from where it was (files without it: from its start pose)
  wall_time = 0.0;
  if (h.timed) memcpy(&wall_time, buf + head + tally.size() * sizeof(double), sizeof(double));
}

/* ----------------------------------------------------------------------
   Hertz contact starts: t_c = 2.87 (m^2 / (R E*^2 V))^(1/5) needs HERTZ_STEPS steps
------------------------------------------------------------------------- */

void WallContacts::bead_start(const ContactBead &b, double vin, double dt, int wall,
                              const char *where, WallReport &report)
{
  *b.vimpact = vin;
  const double R = b.radius;
  const HertzStart h = hertz_start(*damping, estar, b.mass, R, vin, yield_velocity(R, b.mass), core, dt);
  const std::string bead = "Fix wall/mesh: bead " + id(b.tag);
  const std::string at = " at " + gnum(vin, 4) + " m/s";
  if (h.coarse && hertz_error.empty())
    hertz_error = bead + " hits wall " + files[wall] + at + where + coarse_tail(h, dt);
  if (h.below_emin) {
    report.one(bead + at + " against wall " + files[wall] + below_tail(h, *damping));
    return;
  }
  if (h.beyond_core && !warned_core) {
    warned_core = 1;
    // a core whose shell holds the overlap with 5 % to spare, else none fits
    char fit[32];
    snprintf(fit, sizeof(fit), "%.2f", h.fit);
    const std::string cure = h.fit > 0.0
        ? "core " + std::string(fit) + " or smaller, or model impulse"
        : std::string("model impulse");
    report.warning(bead + at + " against wall " + files[wall] + ": its Hertz overlap would " +
                   "reach " + gnum(h.top, 3) + " m, beyond the soft shell (1 - core) R = " +
                   gnum((1.0 - core) * R, 3) + " m; the hard core takes over and the rebound " +
                   "is below e_n = " + gnum(h.en, 4) + ": use " + cure);
  }
}

void WallContacts::rod_start(const ContactBead &a, const ContactBead &b, double *rows, double ms,
                             double R, double vin, double dt, int wall, const char *where,
                             WallReport &report)
{
  const int slot = rod_slot(rows, (double) b.tag, true);
  if (slot < 0) {
    report.one(slots_full(a.tag));
    return;
  }
  rows[slot * ROD_CONTACT_ROW + RVIMP] = vin;
  const HertzStart h =
      hertz_start(*damping, estar, ms, R, vin, yield_velocity(R, ms), core, dt);
  const std::string rod = rod_name(a.tag, b.tag);
  const std::string at = " at " + gnum(vin, 4) + " m/s";
  if (h.coarse && hertz_error.empty())
    hertz_error = rod + " hits wall " + files[wall] + at + where + coarse_tail(h, dt);
  if (h.below_emin) report.one(rod + at + " against wall " + files[wall] + below_tail(h, *damping));
}

void WallContacts::bead_touch(const ContactBead &b, double vn, double dt, int wall,
                              WallReport &report)
{
  if (hertz && *b.vimpact > 0.0) {
    // the bead went through the soft shell while in a contact: counted with that contact
    if (!warned_core) {
      warned_core = 1;
      report.warning("Fix wall/mesh: bead " + id(b.tag) + " hit the hard core (radius " +
                     gnum(core) + " R) of wall " + files[wall] + " at " + gnum(vn, 4) +
                     " m/s while in a Hertz contact (impact speed " + gnum(*b.vimpact, 4) +
                     " m/s): its overlap passed the soft shell (too fast an impact, or a " +
                     "corner, where only the nearest wall acts); the rebound is below e_n");
    }
    return;
  }
  // hertz: the soft shell was crossed within one step, a contact starts at the hard core
  if (hertz) bead_start(b, std::max(vn, 1e-30), dt, wall, " (its hard core, within one step)", report);
  count(wall);
}

/* ---------------------------------------------------------------------- */

void WallContacts::bead_force(WallSweep &walls, const ContactBead &b, bool setup, double step,
                              double dt, const double (*R)[3], WallReport &report)
{
  const double *x = b.x;
  double *fc = b.row;
  // a contact recorded by an earlier run (or a restart): check it against this run's step
  if (setup && *b.vimpact > 0.0) {
    int k, feat;
    double c[3];
    if (walls.nearest(x, b.radius, k, c, feat) >= 0.0)
      bead_start(b, *b.vimpact, dt, walls.triangles()[k].wall,
                 " (a contact carried into this run)", report);
  }
  if (setup && *b.vimpact > 0.0 && fc[CSTEP] == step && fc[CXX] == x[0] && fc[CXY] == x[1] &&
      fc[CXZ] == x[2]) {
    for (int c = 0; c < 3; c++) {
      b.f[c] += fc[CFX + c];
      b.torque[c] += fc[CTX + c];
    }
    return;
  }
  const double Rb = b.radius, m = b.mass, I = 0.4 * m * Rb * Rb;
  int k;
  double n[3], delta;
  if (!walls.bead_contact(x, Rb, n, delta, k)) {
    *b.vimpact = 0.0;
    fc[CSTEP] = -1.0;
    return;
  }
  const int wall = walls.triangles()[k].wall;
  if (*b.vimpact == 0.0) {    // a new contact: its impact speed sets e_n
    bead_start(b, std::max(-dot3(b.v, n), 1e-30), dt, wall, "", report);
    count(wall);
  }
  double F[3] = {0.0, 0.0, 0.0}, tq[3] = {0.0, 0.0, 0.0};
  hertz_wall_force(*damping, estar, mat.friction, Rb, m, I, n, delta, b.v, b.omega, *b.vimpact,
                   yield_velocity(Rb, m), dt, F, tq);
  add3(b.f, F, b.f);
  add3(b.torque, tq, b.torque);
  for (int c = 0; c < 3; c++) {
    fc[CFX + c] = F[c];
    fc[CTX + c] = tq[c];
    fc[CXX + c] = x[c];
  }
  fc[CSTEP] = step;
  if (setup) return;
  double J[3];
  for (int c = 0; c < 3; c++) J[c] = F[c] * dt;
  impulse(wall, J, R);
}

/* ----------------------------------------------------------------------
   hertz rod-edge contact: the spring-dashpot of the beads (same e_n law) at the rod's nearest
   open or convex edge point inside the rod, with the contact point's m*, I* (vf::rod_impact)
   and the rod radius; force and spin torque shared (1 - u) : u by the two beads
------------------------------------------------------------------------- */

void WallContacts::rod_force(WallSweep &walls, const ContactBead &a, const ContactBead &b,
                             double *rows, int seen[ROD_SLOTS], bool setup, double step,
                             double dt, const double (*frame)[3], WallReport &report)
{
  auto share = [&](double u, const double F[3], const double T[3]) {
    for (int k = 0; k < 3; k++) {
      a.change[DPX + k] += (1.0 - u) * F[k];
      a.change[DVX + k] += (1.0 - u) * T[k];
      b.change[DPX + k] += u * F[k];
      b.change[DVX + k] += u * T[k];
    }
  };
  const double tj = (double) b.tag;
  int slot = rod_slot(rows, tj, false);
  if (slot >= 0) seen[slot] = 1;
  const double R = std::min(a.radius, b.radius);
  const double mi = a.mass, mj = b.mass;
  const double Ii = 0.4 * mi * a.radius * a.radius, Ij = 0.4 * mj * b.radius * b.radius;
  double ubest, cbest[3];
  int kbest;
  const double dbest = walls.rod_nearest_edge(a.x, b.x, R, ubest, cbest, kbest);
  const int wall = kbest >= 0 ? walls.triangles()[kbest].wall : -1;
  double *rs = slot >= 0 ? &rows[slot * ROD_CONTACT_ROW] : nullptr;
  if (setup && rs && rs[RVIMP] > 0.0 && kbest >= 0) {
    const double ms = 1.0 / rod_inverse_mass(mi, mj, ubest);
    rod_start(a, b, rows, ms, R, rs[RVIMP], dt, wall, " (a contact carried into this run)",
              report);
  }
  if (setup && rs && rs[RVIMP] > 0.0 && rs[RSTEP] == step && rs[RXI] == a.x[0] &&
      rs[RYI] == a.x[1] && rs[RZI] == a.x[2] && rs[RXJ] == b.x[0] && rs[RYJ] == b.x[1] &&
      rs[RZJ] == b.x[2]) {
    share(rs[RU], &rs[RFX], &rs[RTX]);
    return;
  }
  if (kbest < 0) {    // no overlap: the contact (if any) is over
    if (rs) rs[RPART] = rs[RVIMP] = 0.0;
    return;
  }
  const double u = ubest;
  RodPoint cp;
  // the axis on the edge: no direction
  if (!rod_point(a.x, b.x, a.v, b.v, a.omega, b.omega, mi, mj, Ii, Ij, u, cbest, dbest, R, cp))
    return;
  const double ms = cp.m;
  const double vn = dot3(cp.v, cp.n);
  if (!rs || rs[RVIMP] == 0.0) {    // a new contact: its impact speed sets e_n
    rod_start(a, b, rows, ms, R, std::max(-vn, 1e-30), dt, wall, "", report);
    slot = rod_slot(rows, tj, false);
    if (slot < 0) return;    // only if report.one returned
    seen[slot] = 1;
    rs = &rows[slot * ROD_CONTACT_ROW];
    count_rod(wall);
  }
  double F[3] = {0.0, 0.0, 0.0}, T[3] = {0.0, 0.0, 0.0};
  hertz_wall_force(*damping, estar, mat.friction, R, ms, cp.I, cp.n, cp.delta, cp.v, cp.w,
                   rs[RVIMP], yield_velocity(R, ms), dt, F, T);
  share(u, F, T);
  rs[RU] = u;
  for (int k = 0; k < 3; k++) {
    rs[RFX + k] = F[k];
    rs[RTX + k] = T[k];
    rs[RXI + k] = a.x[k];
    rs[RXJ + k] = b.x[k];
  }
  rs[RSTEP] = step;
  if (!setup) {
    double J[3];
    for (int k = 0; k < 3; k++) J[k] = F[k] * dt;
    impulse(wall, J, frame);
  }
}

/* ---------------------------------------------------------------------- */

bool WallContacts::rod_touch(WallSweep &walls, const ContactBead &a, const ContactBead &b,
                             double *rows, double dt, const double (*frame)[3],
                             WallReport &report)
{
  const double Rb = std::min(a.radius, b.radius);
  const double R = Rb * (hertz ? core : 1.0);
  RodTouch touch;
  if (!walls.rod_first_touch(a.xleg, a.x, b.xleg, b.x, a.v, b.v, R, touch)) return false;
  double da[3], db[3];
  sub3(a.x, a.xleg, da);
  sub3(b.x, b.xleg, db);
  const double u = touch.u, s = touch.s;
  const int wall = walls.triangles()[touch.tri].wall;
  const double mi = a.mass, mj = b.mass;
  const double Ii = 0.4 * mi * a.radius * a.radius, Ij = 0.4 * mj * b.radius * b.radius;
  double vi[3], vj[3], wi[3], wj[3];
  copy3(a.v, vi); copy3(b.v, vj);
  copy3(a.omega, wi); copy3(b.omega, wj);
  double vc[3];
  for (int k = 0; k < 3; k++) vc[k] = (1.0 - u) * vi[k] + u * vj[k];
  const double vn = -dot3(vc, touch.n);
  const double ms = 1.0 / rod_inverse_mass(mi, mj, u);
  const double vy = yield_velocity(Rb, ms);
  int counted = 1;
  if (hertz) {
    const int slot = rod_slot(rows, (double) b.tag, true);
    if (slot < 0) {
      report.one(slots_full(a.tag));
      return false;
    }
    const double *rs = &rows[slot * ROD_CONTACT_ROW];
    if (rs[RVIMP] > 0.0) {
      // through the soft shell while in a contact: counted with that contact
      counted = 0;
      if (!warned_core) {
        warned_core = 1;
        report.warning(rod_name(a.tag, b.tag) + " hit the hard core (radius " + gnum(core) +
                       " R) of wall " + files[wall] + " at " + gnum(vn, 4) +
                       " m/s while in a Hertz contact (impact speed " + gnum(rs[RVIMP], 4) +
                       " m/s): the rebound is below e_n");
      }
    } else {
      rod_start(a, b, rows, ms, Rb, std::max(vn, 1e-30), dt, wall,
                " (its hard core, within one step)", report);
    }
  }
  const double en = restitution(vn, vy);
  const ImpactResult res = rod_impact(mi, mj, Ii, Ij, u, Rb, touch.n, vi, vj, wi, wj, en,
                                      mat.friction);
  // changes: both beads back to their poses at the touch, the rest of their legs to go
  const ContactBead *bead[2] = {&a, &b};
  const double *dpos[2] = {da, db};
  const double *vnew[2] = {vi, vj}, *wnew[2] = {wi, wj};
  for (int e = 0; e < 2; e++) {
    const ContactBead &p = *bead[e];
    double *d = p.change;
    for (int k = 0; k < 3; k++) {
      d[DPX + k] += s * dpos[e][k];
      d[DVX + k] += vnew[e][k] - p.v[k];
      d[DWX + k] += wnew[e][k] - p.omega[k];
    }
    d[DTAU] += (1.0 - s) * p.legtau;
    d[DCOUNT] += 1.0;
  }
  if (counted) count_rod(wall);
  impulse(wall, res.J, frame);
  return true;
}

/* ---------------------------------------------------------------------- */

void BeadImpacts::touch(int t, double vn)
{
  contacts.bead_touch(bead, vn, dt, walls.triangles()[t].wall, report);
}

void BeadImpacts::impulse(int t, const double J[3], const double (*R)[3])
{
  contacts.impulse(walls.triangles()[t].wall, J, frame ? (R ? R : frame) : nullptr);
}

WallStep turning_step(const WallMotion &m, double t0, const double R[3][3])
{
  WallStep turn;
  turn.motion = &m;
  turn.t0 = t0;
  for (int r = 0; r < 3; r++)
    for (int c = 0; c < 3; c++) turn.R[r][c] = R[r][c];
  return turn;
}

std::string bead_start_error(int kind, long long tag, const double x[3], const std::string &file,
                             double d, double R)
{
  const std::string head = "Fix wall/mesh: bead " + id(tag) + " at (" + gnum(x[0]) + ", " +
      gnum(x[1]) + ", " + gnum(x[2]) + ") starts inside wall " + file + ": ";
  if (kind == 1)
    return head + "it overlaps a triangle (distance " + gnum(d) + " < radius " + gnum(R) + ")";
  return head + "it is behind the triangles (their normals point into the fluid); use 'check "
      "no' to allow";
}

std::string rod_start_error(long long tagi, long long tagj, const std::string &file, double d,
                            double R)
{
  return "Fix wall/mesh: the rod from bead " + id(tagi) + " to bead " + id(tagj) +
      " starts across an edge of wall " + file + ": its axis passes " + gnum(d) +
      " m from it, inside the rod's radius " + gnum(R) + " m; use 'check no' to allow";
}

}    // namespace vf
