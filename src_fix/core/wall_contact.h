// The engine-neutral bookkeeping of fix wall/mesh's contacts (docs/fix_wall_mesh.md) besides
// the sweeps of wall_sweep.h: the model settings, the tallies (impacts and impulses per wall,
// rod impacts) with their outputs and restart layout, the Hertz contact state of a bead and the
// rod-contact slots of a handling bead (per-atom rows owned by the adapter), the Hertz contact
// start checks, the per-bead and per-rod Hertz force and the rod impact of a sweep. Messages
// are built here, the same text on every engine, and raised through the adapter's WallReport.
// Engine-neutral: no LAMMPS header, no MPI; plain arrays.
#ifndef VF_WALL_CONTACT_H
#define VF_WALL_CONTACT_H

#include "impact.h"
#include "wall_motion.h"
#include "wall_sweep.h"

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

namespace vf {

// a number as printf %.<digits>g (the messages of every engine)
std::string gnum(double v, int digits = 6);

// The adapter's messages: a warning, or an error that stops this rank (does not return).
class WallReport {
 public:
  virtual ~WallReport() = default;
  virtual void warning(const std::string &msg) = 0;
  virtual void one(const std::string &msg) = 0;
};

// Per bead: its current Hertz contact's last force evaluation (force, torque, the position it
// was evaluated at, its step; -1 = none). Moved with the atom and in restart files.
enum BeadContactRow { CFX, CFY, CFZ, CTX, CTY, CTZ, CXX, CXY, CXZ, CSTEP, BEAD_CONTACT_ROW };

// Per handling bead (the owner of the rod): ROD_SLOTS rods in Hertz contact, each the partner's
// ID (0 = free slot), the impact speed of its contact, and the contact's last force evaluation
// (rod coordinate, force, spin torque, both bead positions, step). Moved with the atom.
enum RodContactRow { RPART, RVIMP, RU, RFX, RFY, RFZ, RTX, RTY, RTZ, RXI, RYI, RZI, RXJ, RYJ,
                     RZJ, RSTEP, ROD_CONTACT_ROW };
constexpr int ROD_SLOTS = 2;
constexpr int ROD_SLOTS_FULL = -2;
// The slot of the rod to partner tj in rows (ROD_SLOTS rows of ROD_CONTACT_ROW); if none:
// create = true takes a free slot (zeroed, partner set, step -1), ROD_SLOTS_FULL if none is
// free; create = false returns -1.
int rod_slot(double *rows, double tj, bool create);
// the rods not seen in a force pass (seen[slot] = 0): their contacts are over
void rod_slots_end(double *rows, const int seen[ROD_SLOTS]);

// Per bead (owned and ghost), the changes of a rod pass: sweeps, the position change back to
// the touch, velocity and spin changes, the rest of the leg and the touch count; force passes:
// force (DPX..) and torque (DVX..).
enum RodChangeRow { DPX, DPY, DPZ, DVX, DVY, DVZ, DWX, DWY, DWZ, DTAU, DCOUNT, ROD_CHANGE_ROW };

// Rod passes (fix wall/mesh rod_contacts): a handled rod (its beads i, j, bond slot m, colour,
// near: it may reach a rod edge in this step) is swept in pass 0..3 (two colours, twice) when
// the pass has its colour and, in the second round, a first-round impact changed one of its
// beads; in the first round when it is near or a bead was changed (moved: per bead, 1 = changed)
struct HandledRod {
  int i, j, m, colour, near;
  int parity = 0;    // the lower bead ID's parity: the colour while both beads are in the group
};
inline bool rod_in_pass(const HandledRod &rod, int pass, const double *moved)
{
  if (rod.colour != pass % 2) return false;
  const bool changed = moved[rod.i] != 0.0 || moved[rod.j] != 0.0;
  return changed || (pass < 2 && rod.near);
}
// After a pass, a bead's changes d (RodChangeRow) added to its velocity v and spin w, and the
// rest of its leg from xleg to sweep: its start p0 and fraction tau (two rods of one colour
// touched it, IDs not in fiber order: it stays). False if no rod touched it.
bool rod_changes(const double *d, const double xleg[3], double v[3], double w[3], double p0[3],
                 double &tau);

// A bead as the contact code sees it (the adapter's atom arrays, in the wall's body frame).
struct ContactBead {
  const double *x, *v, *omega;
  double radius, mass;
  long long tag;
  double *vimpact;     // beads, hertz: impact speed of its contact (0 = none)
  double *row;         // beads, hertz: its BeadContactRow
  double *f, *torque;  // beads, hertz: its force and torque (added into)
  const double *xleg;  // rods: the start of its last straight leg
  double legtau;       // rods: the fraction of the step of that leg
  double *change;      // rods: its RodChangeRow
};

// The atom arrays of the adapter and its per-atom rows (rods: nullptr when off).
struct BeadArrays {
  double **x, **v, **omega, **f, **torque;
  const double *radius, *rmass;
  double *vimpact, **contact;    // hertz: impact speed and BeadContactRow per bead
  double **xleg, *legtau, **change;    // rods: last leg, its fraction, RodChangeRow per bead
  ContactBead bead(int i, long long tag) const
  {
    return {x[i], v[i], omega[i], radius[i], rmass[i], tag, &vimpact[i], contact[i], f[i],
            torque[i], xleg ? xleg[i] : nullptr, legtau ? legtau[i] : 0.0,
            change ? change[i] : nullptr};
  }
};

// Bead-wall contact bookkeeping of one fix: settings, tallies and the per-bead and per-rod
// steps. R (frame) arguments: the rotation of the wall's body frame into the world for the
// pass (turning walls; nullptr: not turning), for the impulses' tallies.
class WallContacts {
 public:
  // settings (fix keywords)
  ImpactMaterial mat;
  bool hertz = false;
  bool vy_mass = false;    // vy mass: the bead's (the rod point's) own mass, else a sphere's
  double core = 0.5;       // hertz: hard-core radius fraction
  std::vector<std::string> files;    // the walls

  // E*, the sphere's V_y, the damping table (hertz) and the tallies of the walls in files
  void init();
  double estar = 0.0, vy_sphere = 0.0;
  std::unique_ptr<HertzDamping> damping;
  double yield_velocity(double R, double m) const
  {
    return vy_mass ? yield_velocity_mass(mat.yield, estar, R, m) : vy_sphere;
  }
  // capsule radius of a rod between beads of radius ri, rj (hertz: its hard core)
  double rod_radius(double ri, double rj) const { return std::min(ri, rj) * (hertz ? core : 1.0); }

  // tallies: per wall its impacts and the impulse on it (x, y, z); then the rod impacts of
  // all walls. sum: the ranks' sum, filled by the adapter.
  std::vector<double> tally, sum;
  void count(int wall) { tally[4 * wall] += 1.0; }
  void count_rod(int wall)
  {
    tally[4 * wall] += 1.0;
    tally[4 * files.size()] += 1.0;
  }
  // impulse J on a bead (body frame) at wall w: the wall gets -J in the world frame
  void impulse(int wall, const double J[3], const double (*R)[3]);
  int ntally() const { return (int) tally.size(); }
  // compute_scalar: the impacts of all walls (of sum); compute_vector beyond the tallies: the
  // walls' time (s) and travel (linear: |V| t in m; rotate: angle in rad; else 0)
  double scalar() const;
  double motion_value(int n, double wall_time, const WallMotion &m) const;
  // global restart: -(number of walls), -(number of triangles) - 1, sum, wall's time; the
  // signs mark the layout with the rod impacts and with the wall's time (older files: without)
  std::vector<double> restart_values(std::size_t ntri, double wall_time) const;
  struct RestartHead {
    int nwall;
    long long ntri;
    bool rodcount, timed;
  };
  static constexpr int RESTART_HEAD = 2;
  RestartHead restart_head(const char *buf) const;
  // the error for a file of other walls ("" if none), the warning for other triangles
  std::string restart_walls(const RestartHead &h, const std::string &id) const;
  std::string restart_triangles(const RestartHead &h, const std::string &id,
                                std::size_t ntri) const;
  // the tallies (the whole sum on rank 0: compute_scalar/vector add up the ranks') and the
  // wall's time (0 in files without it)
  void restart_read(const char *buf, const RestartHead &h, bool rank0, double &wall_time);

  // run state: the hard-core warning was given in this run; hertz: the first unresolved
  // contact of this step on this rank (the adapter raises it on every rank)
  int warned_core = 0;
  std::string hertz_error;

  // hertz: a bead's contact starts (or is carried into a run) at normal speed vin: records vin,
  // which sets e_n for the whole contact, keeps the message if the step does not resolve the
  // contact time (an unresolved spring-dashpot creates energy), stops if e_n is below what the
  // model represents, warns (once a run) if the overlap would reach the hard core
  void bead_start(const ContactBead &b, double vin, double dt, int wall, const char *where,
                  WallReport &report);
  // the same for a rod (beads a, b) with its contact point's mass ms and the rod radius R
  void rod_start(const ContactBead &a, const ContactBead &b, double *rows, double ms, double R,
                 double vin, double dt, int wall, const char *where, WallReport &report);
  // a bead's sweep touches a wall at normal speed vn: counted, hertz: a contact at the hard
  // core (or, in a contact, the once-a-run warning)
  void bead_touch(const ContactBead &b, double vn, double dt, int wall, WallReport &report);

  // hertz: the spring-dashpot of a bead on the nearest feature, added into b.f, b.torque. At a
  // run's setup no time passes (nothing tallied) and a bead that has not moved since the last
  // evaluation gets that force again (recomputing it would use the step's end velocity).
  void bead_force(WallSweep &walls, const ContactBead &b, bool setup, double step, double dt,
                  const double (*R)[3], WallReport &report);
  // hertz: the rod a (handling, rows: its RodContactRow slots) - b at its nearest rod edge:
  // the spring-dashpot of the contact point (m*, I*), force and spin torque shared
  // (1 - u) : u into a.change and b.change (DPX.., DVX..); seen[slot] = 1 for its slot
  void rod_force(WallSweep &walls, const ContactBead &a, const ContactBead &b, double *rows,
                 int seen[ROD_SLOTS], bool setup, double step, double dt, const double (*R)[3],
                 WallReport &report);
  // the rod a - b swept over the legs xleg -> x: its first approaching touch with a rod edge,
  // the rod impact (vf::rod_impact) as changes into a.change and b.change (back to the pose at
  // the touch, velocity and spin, the rest of the leg); hertz: rows as in rod_force.
  // True if it touched.
  bool rod_touch(WallSweep &walls, const ContactBead &a, const ContactBead &b, double *rows,
                 double dt, const double (*R)[3], WallReport &report);
};

// The impact hooks of a bead's sweep: WallContacts::bead_touch and the tallied impulses
// (frame: the pass's rotation, as for WallContacts).
class BeadImpacts : public ImpactHooks {
 public:
  BeadImpacts(WallContacts &c, const WallSweep &w, const ContactBead &b, double dt,
              const double (*frame)[3], WallReport &r) :
      contacts(c), walls(w), bead(b), dt(dt), frame(frame), report(r)
  {
  }
  void touch(int t, double vn) override;
  void impulse(int t, const double J[3], const double (*R)[3]) override;

 private:
  WallContacts &contacts;
  const WallSweep &walls;
  const ContactBead &bead;
  double dt;
  const double (*frame)[3];
  WallReport &report;
};

// the step of a turning wall from t0 at pose R (its middle), for WallSweep::sweep
WallStep turning_step(const WallMotion &m, double t0, const double R[3][3]);

// start checks: the message for a bead that starts inside wall file (kind 1: overlapping a
// triangle at distance d < R; 2: behind the triangles) and for a rod starting across an edge
std::string bead_start_error(int kind, long long tag, const double x[3], const std::string &file,
                             double d, double R);
std::string rod_start_error(long long tagi, long long tagj, const std::string &file, double d,
                            double R);

}    // namespace vf

#endif
