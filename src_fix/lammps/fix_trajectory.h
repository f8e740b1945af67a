/* -*- c++ -*- ----------------------------------------------------------
   vortexfiber: fix trajectory, the text of dump custom (sorted by ID, floats as %.<digits>g)
   written every N steps with faster number formatting. Text in
   src_fix/core/trajectory_text.*, rows and gather in src_fix/mpi/vf_mpi_trajectory.h; this
   class is the LAMMPS glue. Doc page:
   docs/fix_trajectory.md.
------------------------------------------------------------------------- */

#ifndef LMP_FIX_TRAJECTORY_H
#define LMP_FIX_TRAJECTORY_H

#include "fix.h"

#include "trajectory_text.h"

#include <cstdio>
#include <string>
#include <vector>

namespace LAMMPS_NS {

class FixTrajectory : public Fix {
 public:
  FixTrajectory(class LAMMPS *, int, char **);
  ~FixTrajectory() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void end_of_step() override;

 private:
  std::string file;
  FILE *fp;
  std::vector<const vf::TrajColumn *> cols;
  int digits;
  bigint last_step;    // the last frame's step (-1: none): a step is written once
  int warned_order;
  std::vector<double> mine, all;    // this rank's rows (ID first, then the columns); rank 0: all
  std::string text;
  void write_frame();
};

}    // namespace LAMMPS_NS

#endif
