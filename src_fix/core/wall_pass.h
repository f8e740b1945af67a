// The passes of fix wall/mesh over its beads (docs/fix_wall_mesh.md), the same on every
// engine: post_integrate's sweeps with the free-step fast path, the rod passes (two colours,
// twice) with their changes, the hertz force passes and the start checks' scans. The adapter
// supplies its atom arrays (WallAtoms, the pointers of this call) and its communication
// (WallEngine); the MPI reductions and the messages' delivery stay in the adapter.
// Engine-neutral: no LAMMPS header, no MPI; plain arrays.
#ifndef VF_WALL_PASS_H
#define VF_WALL_PASS_H

#include "local_index.h"
#include "wall_contact.h"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace vf {

// the engine's atom IDs (32- or 64-bit)
class Tags {
 public:
  Tags(const int *t) : t32(t) {}
  Tags(const std::int64_t *t) : t64(t) {}
  long long operator[](int i) const { return t32 ? (long long) t32[i] : (long long) t64[i]; }

 private:
  const int *t32 = nullptr;
  const std::int64_t *t64 = nullptr;
};

// rod clearance rows per handling bead (its first bond slots; WallSweep::RodClear each)
constexpr int ROD_CLEAR_SLOTS = 2;
// a bead's search caches emptied: its triangle list (count) and its rods' clearances
inline void clear_bead_caches(int &count, double *rodclear)
{
  count = -1;
  for (int k = 0; k < ROD_CLEAR_SLOTS; k++)
    rodclear[k * WallSweep::ROD_CLEAR + WallSweep::RCTAG] = 0.0;
}

// The adapter's atoms and per-atom rows for one pass (the engine may reallocate them between
// calls). Rod rows are nullptr when rods are off, fsave when the wall does not turn.
struct WallAtoms {
  BeadArrays a;    // x, v, omega, f, torque, radius, rmass; hertz rows; rod legs and changes
  Tags tag;
  const int *mask;
  int groupbit;
  int nlocal, nall;
  const int *num_bond;    // rods: bonds stored per bead
  double *travel;         // per bead: path length swept so far
  int *ccount, **clist;   // per bead: vf::BeadCache
  double **cdist, **cref;
  double **rodclear;      // per handling bead: ROD_CLEAR_SLOTS WallSweep::RodClear rows
  double **rodstate;      // hertz, per handling bead: ROD_SLOTS RodContactRow rows
  double *rodmoved;       // rods: 1 = changed by a rod impact in this step
  double **fsave;         // turning walls: per bead its FrameRow
  BeadCache bead_cache(int i) const { return {&ccount[i], clist[i], cdist[i], cref[i]}; }
  ContactBead bead(int i) const { return a.bead(i, tag[i]); }
};

// The engine's side of the rod passes: forward communication of the fix's per-atom values
// (owned beads to their ghosts), reverse (the ghosts' changes summed on their owners), the
// maximum of n over the ranks, and the rod of bond slot m of owned bead i: its other bead if
// this rank handles the rod (owned or ghost, the closest image), else -1.
class WallEngine {
 public:
  virtual ~WallEngine() = default;
  virtual void forward() = 0;
  virtual void reverse() = 0;
  virtual int max_all(int n) = 0;
  virtual int partner(int i, int m) = 0;
};

// The first bad bead (rod) of a start check on this rank: its ID (1e300: none) and its values
// (beads: x y z, distance, radius, kind + 10 wall; rods: other bead, distance, radius, wall)
struct StartBad {
  double tag = 1e300;
  double info[6] = {0, 0, 0, 0, 0, 0};
};

// One call's view of the fix: its contacts, walls and motion with the pass's pose (frame,
// the step's start t0), the step dt, the settings and the adapter's messages and atoms.
struct WallPass {
  WallContacts &contacts;
  WallSweep &walls;
  const WallMotion &motion;
  const double (*frame)[3];    // the rotation of the body frame into the world (frame_R)
  double t0, dt;
  bool rods, usecache;
  WallReport &report;
  WallAtoms atoms;

  // the pose of this pass for the impulses' tallies (nullptr: not turning)
  const double (*pose() const)[3] { return motion.rotating() ? frame : nullptr; }

  // a run's setup: the search caches emptied (the group's beads or bonds may have changed),
  // the bead diameter as skin (lists rebuilt every ~100 steps at 6.5 m/s in the nozzle scene)
  void begin_run(double rmax);
  // post_integrate: every bead of the group from its step's start x - dt v to x, the free
  // fast path or the sweep, its leg (rods; then the rod passes: rod_contacts)
  void sweep_beads();
  // one bead from p0 over the fraction tau of the step with its velocity, impacts on the
  // way; sets x and (rods) the start and fraction of the last straight leg
  void sweep_bead(int i, double p0[3], double tau);
  // the rod of bond slot m of bead i (to j, radius R) cannot touch a rod edge in this step
  bool rod_far(int i, int m, int j, double R)
  {
    if (!usecache || m >= ROD_CLEAR_SLOTS) return false;
    return walls.rod_far(&atoms.rodclear[i][m * WallSweep::ROD_CLEAR], atoms.a.xleg[i],
                         atoms.a.x[i], atoms.a.xleg[j], atoms.a.x[j], atoms.travel[i],
                         atoms.travel[j], (double) atoms.tag[j], R);
  }
  // the rods this rank handles (list), with near = it may reach a rod edge; true if any does.
  // relist: the rods are looked up again (the partners, once per rod); else the list of an
  // earlier step is kept, valid while the engine's local indices and bonds are unchanged (no
  // neighbour build since). Engine: the adapter's own WallEngine class, so that its partner
  // lookup is a direct call
  template <class Engine> bool rod_list(Engine &e, std::vector<HandledRod> &list, bool relist = true);
  // the rod passes of a step (the docs' two colours, twice); list: the rods of the last step
  // (relist: see rod_list)
  template <class Engine> void rod_contacts(Engine &e, std::vector<HandledRod> &list, bool relist = true)
  {
    // first, whether any rod can reach a rod edge in this step at all (rod_far): if none can,
    // the passes would find no touch
    e.forward();
    const int near = rod_list(e, list, relist) ? 1 : 0;
    if (e.max_all(near)) rod_passes(e, list);
  }
  // moving walls (wall_sweep.h): the group's owned beads' step t0 -> t1 into the wall's body
  // frame (frame: the step's rotation) and back; at an instant t the owned and ghost beads (and
  // the owned beads' forces and torques) into the pose at t (frame: its rotation) and back
  void beads_step_to_body(double t0, double t1);
  void beads_step_to_world(double t1);
  void beads_instant_to_body(double t);
  void beads_instant_to_world();
  // hertz: the beads' (rods') spring-dashpot forces added into f and torque
  void bead_forces(bool setup, double step);
  void rod_forces(WallEngine &e, bool setup, double step);
  // start checks on this rank: beads overlapping or behind a wall (not those in a hertz
  // contact), rods starting across an edge (partner without a missing-bead error)
  StartBad bead_start_scan(double rmax) const;
  template <class Partner> StartBad rod_start_scan(Partner partner) const;

 private:
  void rod_passes(WallEngine &e, const std::vector<HandledRod> &list);
  bool rod_one(const HandledRod &rod, bool far);
};

template <class Engine>
bool WallPass::rod_list(Engine &e, std::vector<HandledRod> &list, bool relist)
{
  if (relist) {
    list.clear();
    for (int i = 0; i < atoms.nlocal; i++) {
      if (!(atoms.mask[i] & atoms.groupbit)) continue;
      for (int m = 0; m < atoms.num_bond[i]; m++) {
        const int j = e.partner(i, m);
        if (j < 0) continue;
        const int parity = (int) (std::min(atoms.tag[i], atoms.tag[j]) % 2);
        list.push_back({i, j, m, parity, 0, parity});
      }
    }
  }
  int near = 0;
  for (HandledRod &rod : list) {
    // a bead that left the group (between two neighbour builds) takes its rods out of the passes
    const bool in = (atoms.mask[rod.i] & atoms.mask[rod.j] & atoms.groupbit) != 0;
    rod.colour = in ? rod.parity : -1;
    const double R = contacts.rod_radius(atoms.a.radius[rod.i], atoms.a.radius[rod.j]);
    rod.near = in && !rod_far(rod.i, rod.m, rod.j, R) ? 1 : 0;
    near |= rod.near;
  }
  return near != 0;
}

template <class Partner> StartBad WallPass::rod_start_scan(Partner partner) const
{
  StartBad bad;
  for (int i = 0; i < atoms.nlocal; i++) {
    if (!(atoms.mask[i] & atoms.groupbit)) continue;
    for (int m = 0; m < atoms.num_bond[i]; m++) {
      const int j = partner(i, m);
      if (j < 0 || !(atoms.mask[j] & atoms.groupbit)) continue;
      const double R = contacts.rod_radius(atoms.a.radius[i], atoms.a.radius[j]);
      double d;
      int t;
      if (walls.rod_starts_across(atoms.a.x[i], atoms.a.x[j], R, d, t) &&
          (double) atoms.tag[i] < bad.tag) {
        bad.tag = (double) atoms.tag[i];
        bad.info[0] = (double) atoms.tag[j];
        bad.info[1] = d;
        bad.info[2] = R;
        bad.info[3] = walls.triangles()[t].wall;
      }
    }
  }
  return bad;
}

// the messages of the start checks from the ranks' first bad bead (rod): tag and info as in
// StartBad, summed over the ranks where the rank's own tag is the smallest
std::string bead_start_message(const WallContacts &c, double tag, const double info[6]);
std::string rod_start_message(const WallContacts &c, double tag, const double info[4]);

}    // namespace vf

#endif
