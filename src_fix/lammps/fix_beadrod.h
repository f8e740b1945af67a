/* -*- c++ -*- ----------------------------------------------------------
   vortexfiber: fix beadrod, the enhanced bead-rod fiber of Peng, Chen & Qi (2026).
   Physics in src_fix/core/beadrod.*; this class is the LAMMPS glue.
------------------------------------------------------------------------- */

#ifndef LMP_FIX_BEADROD_H
#define LMP_FIX_BEADROD_H

#include "fix.h"
#include "rest_state.h"
#include "stability.h"

#include <cstdint>
#include <string>
#include <vector>

namespace LAMMPS_NS {

class FixBeadRod : public Fix {
 public:
  FixBeadRod(class LAMMPS *, int, char **);
  ~FixBeadRod() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void min_setup(int) override;
  void setup_pre_force(int) override;
  void post_integrate() override;
  void pre_force(int) override;
  void post_force(int) override;
  void min_post_force(int) override;
  double compute_scalar() override;
  double compute_vector(int) override;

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
  void *extract(const char *, int &) override;

  // per-bead state, one row of `bead` per atom (owned and ghost)
  enum { PREV, NEXT, LPREV, LNEXT, DPREV, DNEXT, D0X, D0Y, D0Z, PHI0, E3X, E3Y, E3Z,
         ETAX, ETAY, ETAZ, NVAL };

 private:
  template <class T> std::vector<T> allgather(const std::vector<T> &in, int *offset = nullptr);
  bool first_over_ranks(double key, long long vals[4]);
  double youngs, shear;                              // E, G
  double tau;                                        // Kelvin-Voigt retardation time
  double scale_user[3];                              // scale/axial, bending, torsion keywords
  double scale_axial, scale_bending, scale_torsion;  // factors in use (dtcheck auto may lower)
  int rest_straight;                                 // 1 = straight rest state
  int rest_given;                                    // the rest keyword was given
  int restore_mode;     // rest mode read from a restart file (-1: none pending)
  int announced;        // the rest state has been reported in the log
  int nfibers;
  vf::StepRule dtcheck;
  double energy[4], energy_all[4];    // axial, bending, torsion, bead alignment
  int energy_reduced;
  double dt_stable[2];    // largest accepted step, and that of the bending springs alone
  double rodmax, rodmin;                             // longest, shortest rest rod length
  bigint natoms_known, nbonds_known;                 // system size when topology was checked
  double checked_key[8];                             // settings of the last time-step check
  int checked;
  std::string limiting;                              // name of the limiting mode
  double strain_max;      // strain guard: largest |rod strain| allowed (0: off)
  double speed_max;       // speed guard: largest bead speed allowed (0: off)
  double strain_local, strain_all;    // largest |rod strain| of the last step: rank, all (< 0: not reduced)
  int guard;              // evaluate() checks the guards (not in the time-step probes)
  int axis_wanted;        // a fluid-load fix asked for bead_axis: refresh it every step
  // rod partners (PREV, NEXT local indices) of the owned beads found by refresh_axes in
  // pre_force, used once by the same step's evaluate (links_ready), -1 without a rod
  std::vector<int> links;
  int links_ready;
  double **axis;          // per-atom unit tangent (extract "bead_axis")
  double *carried;        // per-atom fiber length carried (extract "bead_length")

  double **bead;    // per-atom state (see enum)
  int own_orient;   // 1: the atoms have no quaternion; this fix carries them in orient
  double **orient;  // per-atom bead orientation (w x y z, body -> space) when own_orient
  double **fbuf;     // forces/torques on owned+ghost beads, one slot per computing bead
  double **frame;    // space-frame bead axis and material normal of owned+ghost beads
  int nmax_buf;

  double **quat() const;
  void set_orient_identity(int i);
  void capture_rest_state();
  std::string molecules_are_fibers(const std::vector<int> &local);
  std::string capture_by_fiber(const std::vector<int> &local);
  void capture_gathered(const std::vector<int> &local);
  void stop_on_failure(const vf::RestFailure &f);
  void note_bytes(bigint step);
  static int molecule_check(int, char *, int &, int *&, char *&, void *);
  static int fiber_rows(int, char *, int &, int *&, char *&, void *);
  static int link_check(int, char *, int &, int *&, char *&, void *);
  // rest-state capture: results of the rendezvous callbacks on this rank, memory bookkeeping
  vf::RestFailure rv_failure;    // first failure of this rank's fibers
  long long rv_conflict[4];      // a bond joining two molecules: its beads and molecules
  long long rv_split[4];         // a molecule of several chains: its ID and chain count
  int rv_nchains;
  // topology check: rods to cut on this rendezvous rank, the first of them (beads, gone bead;
  // gone 0: bond deleted), the first new bond
  int rv_ncut;
  long long rv_cut[4], rv_newbond[4];
  double rv_rodmax, rv_rodmin;
  bigint rv_bytes;                  // memory of the rendezvous step on this rank
  bigint rv_rowbytes;               // of which the rows it returns
  bigint capture_base, capture_peak;
  void restore_from_restart();
  bool check_topology();
  void cut_rod(double *row, int side);
  void grow_buffers(int nall);
  void evaluate();
  void compute();
  void check_timestep();
  void refresh_axes();
  void check_speed();
  void check_strain(int i, int j);
  std::string likely_cause() const;
  vf::StiffnessMode highest_mode(double sa, double sb, double st);
  int partner(int i, int which);
  bool on_fiber(int i) const { return bead[i][PREV] != 0.0 || bead[i][NEXT] != 0.0; }
};

}    // namespace LAMMPS_NS

#endif
