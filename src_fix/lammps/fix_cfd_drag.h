/* -*- c++ -*- ----------------------------------------------------------
   vortexfiber: fix cfd/drag, fluid drag and rotational drag torque from a steady flow field
   (seed section 2.1.2). Physics in src_fix/core/fluid_drag.* and field_grid.*; this class is
   the LAMMPS glue. Doc page: docs/fix_cfd_drag.md.
------------------------------------------------------------------------- */

#ifndef LMP_FIX_CFD_DRAG_H
#define LMP_FIX_CFD_DRAG_H

#include "fix.h"

#include "bead_fluid.h"
#include "dispersion.h"
#include "field_grid.h"
#include "fluid_drag.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class FixCfdDrag : public Fix {
 public:
  FixCfdDrag(class LAMMPS *, int, char **);
  ~FixCfdDrag() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void post_run() override;
  void post_force(int) override;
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
  double memory_usage() override;

  // per-atom output columns; the last three (u' of the eddy) only with dispersion
  enum { UX, UY, UZ, RHO, MU, REP, OX, OY, OZ, NCOL, UPX = NCOL, UPY, UPZ, NCOL_DRW };
  // per-atom eddy state of the discrete random walk: eddy index (0 = none yet), interaction
  // time left (s), the eddy's fluctuation u' (3)
  enum { EIDX, EREM, EUX, EUY, EUZ, NEDDY };

 private:
  vf::FieldGrid grid;
  const vf::DragLaw *law;           // from vf::drag_laws(), resolved once
  const vf::TorqueLaw *torque_law;  // from vf::torque_laws()
  int law_set;
  double rho_user, mu_user;       // < 0: from the field
  double length_user;             // fiber length for the slender-body log; < 0: per fiber
  vf::Outside outside;            // beads outside the fluid
  std::string fiber_id;           // "" = auto, "none" = sphere drag only
  // the fixes that provide the fibers through Fix::extract ("bead_axis", "bead_length")
  struct Fiber {
    Fix *fix;
    double **axis;      // unit tangent per atom (refreshed by the fix before the forces)
    double *length;     // fiber length carried per atom; 0: the bead carries no rod
  };
  std::vector<Fiber> fibers;
  bigint lone_logged;             // beads without rods last reported in the log
  std::vector<double> fiber_length;    // by molecule ID
  vf::FluidTally tally;           // this rank's totals and out-of-range beads
  double total_all[8];            // force (3), torque (3), max Re_p, min relaxation time
  int total_reduced;
  int warned_hi, warned_lo;       // Re_p above / below the law's range already reported
  // out-of-range Re_p is reduced over the ranks (one collective) every WARN_EVERY steps, at
  // setup and at the end of a run, not every step
  static constexpr int WARN_EVERY = 1000;
  double **state;                 // per-atom output: local gas state and Re_p
  int ncol;                       // NCOL, or NCOL_DRW with dispersion
  int drw_on;                     // keyword dispersion drw
  vf::DrwParams drw;
  double **eddy;                  // per-atom eddy state (dispersion only; migrates, restarts)
  int warned_drw;                 // an eddy shorter than the time step already reported

  void fluid_loads(bool advance);
  void fetch_fibers();
  const Fiber *fiber_of(int i) const;
  void measure_fibers();
  void warn_range();
};

}    // namespace LAMMPS_NS

#endif
