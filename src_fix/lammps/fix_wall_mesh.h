/* -*- c++ -*- ----------------------------------------------------------
   vortexfiber: fix wall/mesh, triangle-mesh (STL) walls with the bead-wall impact model of
   Peng, Chen & Qi (2026) section 2.2. The sweeps, searches and contact laws are the core's
   (src_fix/core/wall_sweep.*, impact.*, trimesh.*, wall_motion.*); this class is the LAMMPS
   glue (docs/fix_wall_mesh.md): per-atom storage, communication, tallies and messages.
------------------------------------------------------------------------- */

#ifndef LMP_FIX_WALL_MESH_H
#define LMP_FIX_WALL_MESH_H

#include "fix.h"

#include "impact.h"
#include "trimesh.h"
#include "wall_contact.h"
#include "wall_motion.h"
#include "wall_pass.h"
#include "wall_sweep.h"

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace LAMMPS_NS {

class FixWallMesh : public Fix {
 public:
  FixWallMesh(class LAMMPS *, int, char **);
  ~FixWallMesh() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void post_integrate() override;
  void post_force(int) override;
  double compute_scalar() override;
  double compute_vector(int) override;

  void write_restart(FILE *) override;
  void restart(char *) override;

  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;

 private:
  // the model (keyword model: an entry of vf::wall_models()), the material, the walls' files,
  // the tallies (per wall: impacts, impulse on the wall; rod impacts) and the contact steps
  vf::WallContacts contacts;
  bool hertz() const { return contacts.hertz; }
  int startcheck;
  double scale;         // STL length unit in metres
  vf::WallSweep walls;    // the triangles of all walls, their index and the sweeps
  double rmax;          // largest bead radius in the group
  int index_built;
  int rods;             // rod-wall (capsule) contact on: 1, off: 0
  int rods_active;      // rods on and the atom style has bonds

  int nmax_v;
  double *vimpact;      // hertz: normal speed at the start of the current contact (0 = none)
  // hertz: the contact force and torque of the last force evaluation, the position it was
  // evaluated at and its step (-1 = none; vf::BeadContactRow); a run's setup reuses it, so a
  // run continued or restarted gets the force an uninterrupted run had at that step
  static constexpr int NCACHE = vf::BEAD_CONTACT_ROW, CSTEP = vf::CSTEP;
  double **fcache;

  // rod contact, per owned and ghost bead: the straight last leg of the step (start xleg,
  // fraction of the step legtau), the rod pass's changes (dbuf) and what forward comm carries
  // (vf::RodChangeRow)
  static constexpr int NDBUF = vf::ROD_CHANGE_ROW;
  int nmax_rod;
  double **xleg, *legtau, **dbuf;
  double *rodmoved;     // 1 = the bead was changed by a rod impact in this step

  // hertz rod contacts, per handling bead (the owner of the rod, see rod_contacts): RSLOTS rows
  // of vf::RodContactRow
  static constexpr int NRS = vf::ROD_CONTACT_ROW, RSLOTS = vf::ROD_SLOTS;
  double **rodstate;

  // search cache (rank-local, rebuilt after sorting, exchange and at each run's setup; it only
  // skips triangles and edges that cannot be touched, so results do not depend on it):
  // per bead, its vf::BeadCache rows; per rod (bond slot of the handling bead), the
  // vf::WallSweep::RodClear row
  static constexpr int KMAX = vf::BeadCache::KMAX;
  static constexpr int NRC = vf::WallSweep::ROD_CLEAR;
  static constexpr int RCSLOTS = vf::ROD_CLEAR_SLOTS;
  int usecache;    // cache yes|no
  int nmax_c;
  int *ccount;
  int **clist;
  double **cdist, **cref, **rodclear;
  double *travel;    // per bead: path length swept so far (rods: how far a rod can have moved)
  std::vector<vf::HandledRod> rodlist;    // rod_contacts: the rods this rank handles
  vf::LocalIndexKey rodkey;    // what rodlist was made for
  void clear_caches(int i);

  void grow_rod_buffers();
  class Engine;    // the rod passes' communication and partner lookup (vf::WallEngine)
  int partner(int i, int m);
  void rod_forces(int setup);
  void check_rods_start();
  void build_index();
  void check_start();
  void contact_forces(int setup);
  void stop_on_hertz_error();
  void sum_tallies();    // contacts.sum: the ranks' tallies
  // the core's view of this call's atoms and per-atom rows (the arrays may move between calls)
  vf::WallPass pass(vf::WallReport &report);

  // moving walls (keyword move): the mesh and the search caches stay in the wall's body frame
  // (its pose at time 0); the beads are taken into it for each sweep and force evaluation
  vf::WallMotion motion;
  double wall_time;      // s since the fix was defined, advanced by dt each step; in restarts
  double frame_R[3][3];  // rotation of the body frame into the world frame for this pass
  static constexpr int NFS = vf::FRAME_ROW;
  int nmax_f;
  double **fsave;        // per atom: its vf::FrameRow
  void grow_frame();
  void step_to_body(double t0, double t1);
  void step_to_world(double t1);
  void instant_to_body(double t);
  void instant_to_world();
  double step_t0;        // the wall's time at the start of this step
  // the pose of this pass for the impulses' tallies (frame_R; nullptr: not turning)
  using Pose = const double (*)[3];
  Pose pose() const { return motion.rotating() ? frame_R : nullptr; }
};

}    // namespace LAMMPS_NS

#endif
