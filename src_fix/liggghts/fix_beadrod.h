/* -*- c++ -*- ----------------------------------------------------------
   vortexfiber: fix beadrod on LIGGGHTS 3.8.0 (docs/engines.md). The same fiber as the LAMMPS
   fix (physics in src_fix/core/); this class is the LIGGGHTS glue: the rest state is captured
   by fiber (else gathered) as on LAMMPS, the bead orientations are carried by the fix (the sphere atoms of LIGGGHTS
   have no quaternion), fibers are cut where beads or bonds go (as on LAMMPS).
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
#else

#ifndef VF_LIGGGHTS_FIX_BEADROD_H
#define VF_LIGGGHTS_FIX_BEADROD_H

#include "fix.h"
#include "beadrod_book.h"
#include "beadrod_options.h"
#include "fiber_terms.h"
#include "local_index.h"
#include "rest_exchange.h"
#include "rest_state.h"
#include "stability.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class FixBeadRod : public Fix {
 public:
  FixBeadRod(class LAMMPS *, int, char **);
  ~FixBeadRod();
  int setmask();
  void init();
  void setup(int);
  void setup_pre_force(int);
  void post_integrate();
  void pre_force(int);
  void post_force(int);
  double compute_scalar();
  double compute_vector(int);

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
  void *extract(const char *, int &);

  // per-bead rest state, one row of `bead` per atom (owned and ghost)
  // (the core's packed rest row, rest_exchange.h)
  enum { PREV = vf::REST_PREV, NEXT = vf::REST_NEXT, LPREV = vf::REST_LPREV,
         LNEXT = vf::REST_LNEXT, E3X = vf::REST_E3X, NVAL = vf::REST_NVAL };

 private:
  vf::BeadRodOptions opt;    // the keywords (core beadrod_options.h)
  vf::FiberMaterial mat;     // moduli, damping and the stiffness factors in use
  vf::BeadRodBook book;      // energies, guards, time-step check (core beadrod_book.h)
  int nfibers;
  double rodmax, rodmin;
  bigint natoms_known, nbonds_known;
  int axis_wanted;
  double **axis;
  double *carried;
  double **bead;
  double **orient;    // bead orientation (w x y z, body -> space)
  double **fbuf;
  double **frame;
  int nmax_buf;
  int keep_rows;    // the first setup's set_arrays pass over the group leaves the rows alone

  void capture_rest_state();
  std::string molecules_are_fibers(const std::vector<int> &local);
  std::string capture_by_fiber(const std::vector<int> &local);
  void capture_gathered(const std::vector<int> &local);
  void stop_on_failure(const vf::RestFailure &f);
  void note_bytes(bigint step);
  bigint capture_base, capture_peak;    // memory of the rest-state capture on this rank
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
  // rod partners (PREV, NEXT local indices) of the owned beads, -1 without a rod: looked up
  // again after a neighbour build or a cut (links_key, find_links)
  std::vector<int> links;
  vf::LocalIndexKey links_key;
  void find_links();
  bool on_fiber(int i) const { return bead[i][PREV] != 0.0 || bead[i][NEXT] != 0.0; }
};

}    // namespace LAMMPS_NS

#endif
#endif
