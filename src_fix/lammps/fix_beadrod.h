/* -*- c++ -*- ----------------------------------------------------------
   vortexfiber: fix beadrod, the enhanced bead-rod fiber of Peng, Chen & Qi (2026).
   Physics in src_fix/core/beadrod.*; this class is the LAMMPS glue.
------------------------------------------------------------------------- */

#ifndef LMP_FIX_BEADROD_H
#define LMP_FIX_BEADROD_H

#include "fix.h"
#include "beadrod_book.h"
#include "beadrod_options.h"
#include "fiber_terms.h"
#include "fiber_topology.h"
#include "local_index.h"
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
  // (the core's packed rest row, rest_exchange.h)
  enum { PREV = vf::REST_PREV, NEXT = vf::REST_NEXT, LPREV = vf::REST_LPREV,
         LNEXT = vf::REST_LNEXT, D0X = vf::REST_D0X, D0Y, D0Z, PHI0 = vf::REST_PHI0,
         E3X = vf::REST_E3X, ETAX = vf::REST_ETAX, NVAL = vf::REST_NVAL };

 private:
  vf::BeadRodOptions opt;    // the keywords (core beadrod_options.h)
  vf::FiberMaterial mat;     // moduli, damping and the stiffness factors in use (dtcheck auto may lower)
  vf::BeadRodBook book;      // energies, guards, time-step check (core beadrod_book.h)
  int restore_mode;     // rest mode read from a restart file (-1: none pending)
  int announced;        // the rest state has been reported in the log
  int nfibers;
  double rodmax, rodmin;                             // longest, shortest rest rod length
  bigint natoms_known, nbonds_known;                 // system size when topology was checked
  int axis_wanted;        // a fluid-load fix asked for bead_axis: refresh it every step
  // rod partners (PREV, NEXT local indices) of the owned beads, -1 without a rod: looked up
  // again after a neighbour build or a cut (links_key, find_links)
  std::vector<int> links;
  vf::LocalIndexKey links_key;
  void find_links();
  double **axis;          // per-atom unit tangent (extract "bead_axis")
  double *carried;        // per-atom fiber length carried (extract "bead_length")

  double **bead;    // per-atom state (see enum)
  int own_orient;   // 1: the atoms have no quaternion; this fix carries them in orient
  double **orient;  // per-atom bead orientation (w x y z, body -> space) when own_orient
  double **fbuf;     // forces/torques on owned+ghost beads, one slot per computing bead
  double **frame;    // space-frame bead axis and material normal of owned+ghost beads
  int nmax_buf;

  double **quat() const;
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
  vf::RankFact rv_conflict;      // a bond joining two molecules: its beads and molecules
  vf::RankFact rv_split;         // a molecule of several chains: its ID and chain count
  int rv_nchains;
  // topology check: rods to cut on this rendezvous rank, the first of them (beads, gone bead;
  // gone 0: bond deleted), the first new bond
  int rv_ncut;
  vf::RankFact rv_cut, rv_newbond;
  double rv_rodmax, rv_rodmin;
  bigint rv_bytes;                  // memory of the rendezvous step on this rank
  bigint rv_rowbytes;               // of which the rows it returns
  bigint capture_base, capture_peak;
  void restore_from_restart();
  bool check_topology();
  void grow_buffers(int nall);
  void evaluate(bool guards = false);    // guards: check the rods' strains (not in the probes)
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
