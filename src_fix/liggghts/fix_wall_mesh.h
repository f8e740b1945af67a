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
#include "wall_motion.h"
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
  enum { VY_SPHERE, VY_MASS };
  vf::WallContact model;
  bool hertz() const { return model == vf::WallContact::HERTZ; }
  int vymode, startcheck, usecache, rods, rods_active;
  double scale, core;
  vf::ImpactMaterial mat;
  double estar, vy_sphere, rmax;
  std::vector<std::string> files;
  vf::WallSweep walls;
  std::unique_ptr<vf::HertzDamping> damping;
  int index_built, warned_core, keep_rows;
  std::string hertz_error;
  std::vector<double> tally, tally_all;    // per wall: impacts, impulse (x y z); rod impacts

  // per atom: hertz contact (impact speed; last force, torque, position, step), the search
  // cache (vf::BeadCache), path travelled, the moving-wall frame row (vf::FrameRow)
  enum { CFX, CFY, CFZ, CTX, CTY, CTZ, CXX, CXY, CXZ, CSTEP, NCACHE };
  static constexpr int KMAX = vf::BeadCache::KMAX;
  int nmax;
  double *vimpact, **fcache;
  int *ccount, **clist;
  double **cdist, **cref, *travel, **fsave;
  vf::BeadCache bead_cache(int i) { return {&ccount[i], clist[i], cdist[i], cref[i]}; }
  void clear_caches(int i);

  // rods, per owned and ghost bead: the last straight leg (xleg, legtau), the rod pass's
  // changes (dbuf), changed by a rod impact (rodmoved); hertz rod states and rod clearances
  // per handling bead
  enum { DPX, DPY, DPZ, DVX, DVY, DVZ, DWX, DWY, DWZ, DTAU, DCOUNT, NDBUF };
  enum { RPART, RVIMP, RU, RFX, RFY, RFZ, RTX, RTY, RTZ, RXI, RYI, RZI, RXJ, RYJ, RZJ, RSTEP, NRS };
  static constexpr int RSLOTS = 2, RCSLOTS = 2, NRC = vf::WallSweep::ROD_CLEAR;
  int nmax_rod;
  double **xleg, *legtau, **dbuf, *rodmoved, **rodstate, **rodclear;
  std::vector<std::array<int, 5>> rodlist;
  void grow_rod_buffers();
  int partner(int i, int m);
  bool rod_far(int i, int m, int j, double R);
  void rod_contacts();
  int rod_one(int i, int j, int m);
  void rod_forces(int setup);
  int rod_slot(int i, double tj, int create);
  void rod_contact_start(int i, double tj, double ms, double R, double vin, int wall,
                         const char *where);

  // moving walls (keyword move): the beads are taken into the wall's body frame and back
  vf::WallMotion motion;
  double wall_time, step_t0;
  double frame_R[3][3];

  void build_index();
  void check_start();
  void check_rods_start();
  double yield_velocity(int i) const;
  void sweep_bead(int i, double p0[3], double tau);
  void contact_forces(int setup);
  void hertz_contact_start(int i, double vin, int wall, const char *where);
  void stop_on_hertz_error();
  void tally_impulse(int wall, const double J[3], const double (*R)[3] = nullptr);
  void step_to_body(double t0, double t1);
  void step_to_world(double t1);
  void instant_to_body(double t);
  void instant_to_world();
};

}    // namespace LAMMPS_NS

#endif
#endif
