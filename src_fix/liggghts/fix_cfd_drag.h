/* -*- c++ -*- ----------------------------------------------------------
   vortexfiber: fix cfd/drag on LIGGGHTS 3.8.0 (docs/fix_cfd_drag.md, docs/engines.md): drag
   and rotational torque from a steady flow field. Physics in src_fix/core/ (bead_fluid.h,
   fluid_drag.h, field_grid.h); this class is the LIGGGHTS glue. Turbulent dispersion
   (keyword dispersion drw) is not offered on LIGGGHTS.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
#else

#ifndef VF_LIGGGHTS_FIX_CFD_DRAG_H
#define VF_LIGGGHTS_FIX_CFD_DRAG_H

#include "fix.h"

#include "bead_fluid.h"
#include "field_grid.h"
#include "fluid_drag.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class FixCfdDrag : public Fix {
 public:
  FixCfdDrag(class LAMMPS *, int, char **);
  ~FixCfdDrag();
  int setmask();
  void init();
  void setup(int);
  void post_run();
  void post_force(int);
  double compute_vector(int);
  void grow_arrays(int);
  void copy_arrays(int, int, int);
  double memory_usage();

  // per-atom output columns (as on LAMMPS)
  enum { UX, UY, UZ, RHO, MU, REP, OX, OY, OZ, NCOL };

 private:
  vf::FieldGrid grid;
  const vf::DragLaw *law;
  const vf::TorqueLaw *torque_law;
  int law_set;
  double rho_user, mu_user, length_user;
  vf::Outside outside;
  std::string fiber_id;
  struct Fiber {
    Fix *fix;
    double **axis;
    double *length;
  };
  std::vector<Fiber> fibers;
  std::vector<double> fiber_length;    // by molecule ID
  vf::FluidTally tally;    // this rank's totals and out-of-range beads
  double total_all[8];
  int total_reduced;
  int warned_hi, warned_lo;
  // out-of-range Re_p is reduced over the ranks (one collective) every WARN_EVERY steps, at
  // setup and at the end of a run, not every step
  static constexpr int WARN_EVERY = 1000;
  double **state;

  void fluid_loads();
  void fetch_fibers();
  const Fiber *fiber_of(int i) const;
  void measure_fibers();
  void warn_range();
};

}    // namespace LAMMPS_NS

#endif
#endif
