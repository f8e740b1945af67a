/* -*- c++ -*- ----------------------------------------------------------
   vortexfiber: fix wall/mesh, triangle-mesh (STL) walls with the bead-wall impact model of
   Peng, Chen & Qi (2026) section 2.2. Geometry and contact laws in src_fix/core/trimesh.*,
   src_fix/core/impact.*, wall motion in src_fix/core/wall_motion.*; this class is the LAMMPS
   glue (docs/fix_wall_mesh.md).
------------------------------------------------------------------------- */

#ifndef LMP_FIX_WALL_MESH_H
#define LMP_FIX_WALL_MESH_H

#include "fix.h"

#include "impact.h"
#include "trimesh.h"
#include "wall_motion.h"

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
  enum { VY_SPHERE, VY_MASS };
  vf::WallContact model;    // of the entry of vf::wall_models() named by keyword model
  bool hertz() const { return model == vf::WallContact::HERTZ; }
  int vymode, startcheck;
  double scale;         // STL length unit in metres
  double core;          // hertz: hard-core radius fraction for the no-tunnelling sweep
  vf::ImpactMaterial mat;
  double estar, vy_sphere;
  std::vector<std::string> files;
  std::vector<vf::Triangle> tri;
  std::vector<char> rodedge;    // per triangle edge: rods test it (open or convex, once)
  std::vector<double> rodbox;   // per triangle with a rod edge: its box (lo, hi); else empty
  vf::MeshIndex index;
  std::unique_ptr<vf::HertzDamping> damping;
  double rmax;          // largest bead radius in the group
  int index_built;
  int rods;             // rod-wall (capsule) contact on: 1, off: 0
  int rods_active;      // rods on and the atom style has bonds
  int warned_core;      // hertz: the hard-core warning was given in this run
  std::string hertz_error;    // hertz: the first unresolved contact of this step on this rank

  // per wall: impacts, impulse on the wall (x, y, z); local and summed
  std::vector<double> tally, tally_all;
  int nmax_v;
  double *vimpact;      // hertz: normal speed at the start of the current contact (0 = none)
  // hertz: the contact force and torque of the last force evaluation, the position it was
  // evaluated at and its step (-1 = none); a run's setup reuses it, so a run continued or
  // restarted gets the force an uninterrupted run had at that step
  enum { CFX, CFY, CFZ, CTX, CTY, CTZ, CXX, CXY, CXZ, CSTEP, NCACHE };
  double **fcache;
  std::vector<int> cand;

  // rod contact, per owned and ghost bead: the straight last leg of the step (start xleg,
  // fraction of the step legtau), the rod pass's changes (dbuf) and what forward comm carries
  enum { DPX, DPY, DPZ, DVX, DVY, DVZ, DWX, DWY, DWZ, DTAU, DCOUNT, NDBUF };
  int nmax_rod;
  double **xleg, *legtau, **dbuf;
  double *rodmoved;     // 1 = the bead was changed by a rod impact in this step

  // hertz rod contacts, per handling bead (the owner of the rod, see rod_contacts): RSLOTS rods,
  // each the partner's ID (0 = none), the impact speed of its contact, and the contact's last
  // force evaluation (rod coordinate, force, spin torque, both bead positions, step)
  enum { RPART, RVIMP, RU, RFX, RFY, RFZ, RTX, RTY, RTZ, RXI, RYI, RZI, RXJ, RYJ, RZJ, RSTEP, NRS };
  static constexpr int RSLOTS = 2;
  double **rodstate;

  // search cache (rank-local, rebuilt after sorting, exchange and at each run's setup; it only
  // skips triangles and edges that cannot be touched, so results do not depend on it):
  // per bead, the triangles within radius + skin of a reference position (sorted by distance
  // from it; count -1 = none yet, -2 = too many: full search); per rod (bond slot of the
  // handling bead), a lower bound of the distance from a reference point to every rod edge
  static constexpr int KMAX = 24;    // triangles per bead list
  enum { RCX, RCY, RCZ, RCLEAR, RHALF, RCTAG, RTI, RTJ, NRC };
  static constexpr int RCSLOTS = 2;
  double skin;
  int usecache;    // cache yes|no
  int nmax_c;
  int *ccount;
  int **clist;
  double **cdist, **cref, **rodclear;
  double *travel;    // per bead: path length swept so far (rods: how far a rod can have moved)
  std::vector<std::array<int, 5>> rodlist;    // rod_contacts: handled rods (i, j, m, colour, near)
  void bead_candidates(int i, const double p0[3], const double d[3], double R);
  bool rod_far(int i, int m, int j, double R);
  void clear_caches(int i);

  void grow_rod_buffers();
  void rod_forces(int setup);
  int rod_slot(int i, double tj, int create);
  void rod_contact_start(int i, double tj, double ms, double R, double vin, int wall,
                         const char *where);
  void sweep_bead(int i, double p0[3], double tau);
  void rod_contacts();
  int rod_one(int i, int j, int m);
  void check_rods_start();
  void build_index();
  void check_start();
  double yield_velocity(int i) const;
  double nearest(const double p[3], double range, int &k, double c[3], int &feature);
  void contact_forces(int setup);
  void hertz_contact_start(int i, double vin, int wall, const char *where);
  void stop_on_hertz_error();

  // moving walls (keyword move): the mesh and the search caches stay in the wall's body frame
  // (its pose at time 0); the beads are taken into it for each sweep and force evaluation
  vf::WallMotion motion;
  double wall_time;      // s since the fix was defined, advanced by dt each step; in restarts
  double frame_R[3][3];  // rotation of the body frame into the world frame for this pass
  enum { SX, SY, SZ, SVX, SVY, SVZ, SWX, SWY, SWZ, SBVX, SBVY, SBVZ, SBWX, SBWY, SBWZ, NFS };
  int nmax_f;
  double **fsave;        // per atom: world position, velocity, spin; body velocity and spin
  void grow_frame();
  void step_to_body(double t0, double t1);
  void step_to_world(double t1);
  void instant_to_body(double t);
  void instant_to_world();
  double step_t0;        // the wall's time at the start of this step
  void touch_velocity(int i, double tc, const double pc[3], double Rc[3][3], double vkeep[3],
                      double wkeep[3], double vin[3], double win[3]);
  void touch_done(int i, const double Rc[3][3], const double vkeep[3], const double wkeep[3],
                  const double vin[3], const double win[3]);
  // the wall gets -J (R: the pose of J's frame, default frame_R)
  void tally_impulse(int wall, const double J[3], const double (*R)[3] = nullptr);
};

}    // namespace LAMMPS_NS

#endif
