/* ----------------------------------------------------------------------
   vortexfiber-liggghts: LIGGGHTS 3.8.0 (Debian's libliggghts) with the vortexfiber fixes.
   Behaves like LIGGGHTS's own `liggghts`: the same command-line options (-in, -var, -log,
   -screen, ...), MPI through the library's MPI (mpirun -np N vortexfiber-liggghts ...). The
   fixes are entered into the style table of Modify before the input is read (docs/engines.md).
------------------------------------------------------------------------- */

#include "fix_beadrod.h"
#include "fix_cfd_drag.h"
#include "fix_trajectory.h"
#include "fix_wall_mesh.h"

#include "input.h"
#include "lammps.h"
#include "modify.h"
#include "signal_handling.h"

#include <map>
#include <csignal>
#include <mpi.h>
#include <string>

using namespace LAMMPS_NS;

namespace {

// Modify's style table of fixes is a private member in LIGGGHTS 3.8.0. Its address is taken
// in an explicit template instantiation, where access checking does not apply to the template
// arguments; the friend function defined there hands the member pointer out.
using FixCreator = Fix *(*) (LAMMPS *, int, char **);
using FixMap = std::map<std::string, FixCreator> *Modify::*;

struct FixMapAccess {
  friend FixMap fix_map_member(FixMapAccess);
};

template <FixMap member> struct FixMapExport {
  friend FixMap fix_map_member(FixMapAccess) { return member; }
};

template struct FixMapExport<&Modify::fix_map>;

FixMap fix_map_member(FixMapAccess);

template <class T> Fix *create_fix(LAMMPS *lmp, int narg, char **arg)
{
  return new T(lmp, narg, arg);
}

void register_fixes(LAMMPS *lmp)
{
  std::map<std::string, FixCreator> &styles = *(lmp->modify->*fix_map_member(FixMapAccess()));
  styles["beadrod"] = &create_fix<FixBeadRod>;
  styles["cfd/drag"] = &create_fix<FixCfdDrag>;
  styles["wall/mesh"] = &create_fix<FixWallMesh>;
  styles["trajectory"] = &create_fix<FixTrajectory>;
}

}    // namespace

int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);
  // as `liggghts` does: SIGINT stops the run at the next step, SIGUSR1 asks for a restart file
  signal(SIGINT, SignalHandler::int_handler);
  signal(SIGUSR1, SignalHandler::usr1_handler);
  LAMMPS *lmp = new LAMMPS(argc, argv, MPI_COMM_WORLD);
  register_fixes(lmp);
  lmp->input->file();
  delete lmp;
  MPI_Barrier(MPI_COMM_WORLD);
  MPI_Finalize();
  return 0;
}
