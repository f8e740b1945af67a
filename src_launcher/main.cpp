/* ----------------------------------------------------------------------
   vortexfiber-lmp: LAMMPS with the vortexfiber fixes, for a LAMMPS library without the PLUGIN
   package (Debian's liblammps 20220106). Behaves like lmp: the same command-line options (-in,
   -var, -log, -screen, ...), MPI through the library's MPI (mpirun -np N vortexfiber-lmp ...).
   The fixes are entered into the style table of Modify (fix_map) before the input is read.
   `clear` makes a new Modify with the library's styles only: docs/engines.md.
------------------------------------------------------------------------- */

#include "fix_beadrod.h"
#include "fix_cfd_drag.h"
#include "fix_trajectory.h"
#include "fix_wall_mesh.h"

#include "input.h"
#include "lammps.h"
#include "modify.h"

#include <mpi.h>

using namespace LAMMPS_NS;

namespace {

template <class T> Fix *create_fix(LAMMPS *lmp, int narg, char **arg)
{
  return new T(lmp, narg, arg);
}

void register_fixes(LAMMPS *lmp)
{
  auto &styles = *lmp->modify->fix_map;
  styles["beadrod"] = &create_fix<FixBeadRod>;
  styles["cfd/drag"] = &create_fix<FixCfdDrag>;
  styles["wall/mesh"] = &create_fix<FixWallMesh>;
  styles["trajectory"] = &create_fix<FixTrajectory>;
}

}    // namespace

int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);
  auto *lmp = new LAMMPS(argc, argv, MPI_COMM_WORLD);
  register_fixes(lmp);
  lmp->input->file();
  delete lmp;
  MPI_Barrier(MPI_COMM_WORLD);
  MPI_Finalize();
  return 0;
}
