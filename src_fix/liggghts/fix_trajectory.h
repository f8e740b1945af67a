/* -*- c++ -*- ----------------------------------------------------------
   vortexfiber: fix trajectory on LIGGGHTS 3.8.0 (docs/fix_trajectory.md, docs/engines.md): the
   text of dump custom (sorted by ID, floats as %.<digits>g) every N steps, as on LAMMPS. Text in
   src_fix/core/trajectory_text.*, rows and gather in src_fix/mpi/vf_mpi_trajectory.h; this
   class is the LIGGGHTS glue.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
#else

#ifndef VF_LIGGGHTS_FIX_TRAJECTORY_H
#define VF_LIGGGHTS_FIX_TRAJECTORY_H

#include "fix.h"

#include "trajectory_text.h"

#include <cstdio>
#include <string>
#include <vector>

namespace LAMMPS_NS {

class FixTrajectory : public Fix {
 public:
  FixTrajectory(class LAMMPS *, int, char **);
  ~FixTrajectory();
  int setmask();
  void init();
  void setup(int);
  void end_of_step();

 private:
  std::string file;
  FILE *fp;
  std::vector<const vf::TrajColumn *> cols;
  int digits;
  bigint last_step;    // the last frame's step (-1: none): a step is written once
  int warned_order;
  std::vector<double> mine, all;
  std::string text;
  void write_frame();
};

}    // namespace LAMMPS_NS

#endif
#endif
