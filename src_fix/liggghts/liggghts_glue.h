/* -*- c++ -*- ----------------------------------------------------------
   vortexfiber on LIGGGHTS 3.8.0 (LAMMPS API of 2013): the few helpers its adapters share.
   The library has no fmt and no utils:: (messages are built as strings), Error takes a plain
   C string, and log messages go to the screen and the log file of rank 0.
------------------------------------------------------------------------- */

#ifndef VF_LIGGGHTS_GLUE_H
#define VF_LIGGGHTS_GLUE_H

#include "comm.h"
#include "error.h"
#include "force.h"
#include "lammps.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mpi.h>
#include <string>

namespace vf_liggghts {

// a number as printf %.<digits>g
inline std::string num(double v, int digits = 6)
{
  char buf[64];
  snprintf(buf, sizeof(buf), "%.*g", digits, v);
  return buf;
}
inline std::string num(long long v) { return std::to_string(v); }
inline std::string num(int v) { return std::to_string(v); }

// rank 0 writes msg to the screen and the log file
inline void log(LAMMPS_NS::LAMMPS *lmp, const std::string &msg)
{
  if (lmp->comm->me != 0) return;
  if (lmp->screen) fputs(msg.c_str(), lmp->screen);
  if (lmp->logfile) fputs(msg.c_str(), lmp->logfile);
}

// a copy of the message that is never freed: LIGGGHTS keeps the pointer and prints the message
// again while the process exits, after the caller's strings are gone
inline const char *lasting(const std::string &msg)
{
  return strdup(msg.c_str());
}

[[noreturn]] inline void all(LAMMPS_NS::LAMMPS *lmp, const char *file, int line,
                             const std::string &msg)
{
  lmp->error->all(file, line, lasting(msg));
  exit(1);    // not reached: Error::all ends the run
}

// Error::one of LIGGGHTS 3.8.0 aborts without flushing the screen, so a message to a pipe was
// lost: the same text, flushed, then the abort
[[noreturn]] inline void one(LAMMPS_NS::LAMMPS *lmp, const char *file, int line,
                             const std::string &msg)
{
  int me = 0;
  MPI_Comm_rank(lmp->world, &me);
  const std::string text = "ERROR on proc " + std::to_string(me) + ": " + msg + " (" + file + ":" +
      std::to_string(line) + ")\n";
  for (FILE *f : {lmp->screen, lmp->logfile})
    if (f) {
      fputs(text.c_str(), f);
      fflush(f);
    }
  MPI_Abort(lmp->world, 1);
  exit(1);
}

// a floating-point argument (LIGGGHTS's check: an error names a non-number)
inline double numeric(LAMMPS_NS::LAMMPS *lmp, const char *file, int line, const char *str)
{
  return lmp->force->numeric(file, line, str);
}

}    // namespace vf_liggghts

#endif
