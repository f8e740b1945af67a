/* -*- c++ -*- ----------------------------------------------------------
   vortexfiber: fix wall/mesh on LIGGGHTS 3.8.0 (docs/fix_wall_mesh.md, docs/engines.md). The
   same walls as the LAMMPS fix: the sweeps, searches and contact laws are the core's
   (src_fix/core/wall_sweep.*); this class is the LIGGGHTS glue: per-atom storage, the
   communication of the rod passes (pack_comm / pack_reverse_comm), tallies and messages.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
#else

#ifndef VF_LIGGGHTS_FIX_WALL_MESH_H
#define VF_LIGGGHTS_FIX_WALL_MESH_H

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
  ~FixWallMesh();
  int setmask();
  void init();
  void setup(int);
  void post_integrate();
  void post_force(int);
  double compute_scalar();
  double compute_vector(int);
  void write_restart(FILE *);
  void restart(char *);

  void grow_arrays(int);
  void copy_arrays(int, int, int);
  void pre_set_arrays();
  void set_arrays(int);
  int pack_exchange(int, double *);
  int unpack_exchange(int, double *);
  int pack_restart(int, double *);
  void unpack_restart(int, int);
  int size_restart(int);
  int maxsize_restart();
  int pack_comm(int, int *, double *, int, int *);
  void unpack_comm(int, int, double *);
  int pack_reverse_comm(int, int, double *);
  void unpack_reverse_comm(int, int *, double *);
  double memory_usage();

 private:
  // model, material, walls' files, tallies and the contact steps (as on LAMMPS)
  vf::WallContacts contacts;
  bool hertz() const { return contacts.hertz; }
  int startcheck, usecache, rods, rods_active;
  double scale, rmax;
  vf::WallSweep walls;
  int index_built, keep_rows;

  // per atom: hertz contact (impact speed; vf::BeadContactRow), the search cache
  // (vf::BeadCache), path travelled, the moving-wall frame row (vf::FrameRow)
  static constexpr int NCACHE = vf::BEAD_CONTACT_ROW, CSTEP = vf::CSTEP;
  static constexpr int KMAX = vf::BeadCache::KMAX;
  int nmax;
  double *vimpact, **fcache;
  int *ccount, **clist;
  double **cdist, **cref, *travel, **fsave;
  void clear_caches(int i);

  // rods, per owned and ghost bead: the last straight leg (xleg, legtau), the rod pass's
  // changes (dbuf), changed by a rod impact (rodmoved); hertz rod states and rod clearances
  // per handling bead (vf::RodChangeRow, vf::RodContactRow)
  static constexpr int NDBUF = vf::ROD_CHANGE_ROW, NRS = vf::ROD_CONTACT_ROW;
  static constexpr int RSLOTS = vf::ROD_SLOTS, RCSLOTS = vf::ROD_CLEAR_SLOTS, NRC = vf::WallSweep::ROD_CLEAR;
  int nmax_rod;
  double **xleg, *legtau, **dbuf, *rodmoved, **rodstate, **rodclear;
  std::vector<vf::HandledRod> rodlist;
  vf::LocalIndexKey rodkey;    // what rodlist was made for
  void grow_rod_buffers();
  class Engine;    // the rod passes' communication and partner lookup (vf::WallEngine)
  int partner(int i, int m);
  void rod_forces(int setup);
  // the core's view of this call's atoms and per-atom rows (the arrays may move between calls)
  vf::WallPass pass(vf::WallReport &report);

  // moving walls (keyword move): the beads are taken into the wall's body frame and back
  vf::WallMotion motion;
  double wall_time, step_t0;
  double frame_R[3][3];

  void build_index();
  void check_start();
  void check_rods_start();
  void contact_forces(int setup);
  void stop_on_hertz_error();
  void sum_tallies();    // contacts.sum: the ranks' tallies
  // the pose of this pass for the impulses' tallies (frame_R; NULL: not turning)
  typedef const double (*Pose)[3];
  Pose pose() const { return motion.rotating() ? frame_R : NULL; }
  void step_to_body(double t0, double t1);
  void step_to_world(double t1);
  void instant_to_body(double t);
  void instant_to_world();
};

}    // namespace LAMMPS_NS

#endif
#endif
