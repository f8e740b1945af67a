/* ----------------------------------------------------------------------
   vortexfiber: fix trajectory on LIGGGHTS 3.8.0 (docs/fix_trajectory.md)
     fix ID group-ID trajectory N file column ... [digits D]
   Every N steps (and at a run's start on a multiple of N) the group's atoms, sorted by ID, as
   dump custom writes them with dump_modify sort id and a %.<D>g format for every float column:
   the same bytes. Rank 0 gathers the rows and writes.
------------------------------------------------------------------------- */

#include "fix_trajectory.h"

#include "liggghts_glue.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "modify.h"
#include "update.h"

#include "vf_mpi_trajectory.h"

#include <cerrno>
#include <cstring>
#include <mpi.h>

using namespace LAMMPS_NS;
using namespace FixConst;

FixTrajectory::FixTrajectory(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), fp(NULL), digits(6), last_step(-1), warned_order(0)
{
  auto fail = [&](const std::string &m) { vf_liggghts::all(lmp, FLERR, m); };
  if (narg < 6) fail("Illegal fix trajectory command: missing argument(s)");
  nevery = force->inumeric(FLERR, arg[3]);
  if (nevery <= 0) fail(std::string("Fix trajectory N must be > 0, got ") + arg[3]);
  file = arg[4];
  for (int iarg = 5; iarg < narg; iarg++) {
    const std::string key = arg[iarg];
    if (key == "digits") {
      if (iarg + 2 > narg) fail("Illegal fix trajectory digits command: missing argument(s)");
      digits = force->inumeric(FLERR, arg[++iarg]);
      if (digits < 1 || digits > 17)
        fail(std::string("Fix trajectory digits must be 1 to 17, got ") + arg[iarg]);
      continue;
    }
    const vf::TrajColumn *c = vf::trajectory_columns().find(key);
    if (!c) fail("Fix trajectory: " + vf::trajectory_columns().unknown(key));
    cols.push_back(c);
  }
  if (cols.empty()) fail("Fix trajectory needs at least one column");
  if (const vf::TrajColumn *c = vf_mpi::missing_column(atom, cols))
    fail(std::string("Fix trajectory column ") + c->name + " needs an atom style that has it");
  if (comm->me == 0) {
    fp = fopen(file.c_str(), "w");
    if (!fp) vf_liggghts::one(lmp, FLERR, "Fix trajectory cannot open file " + file + ": " + strerror(errno));
  }
}

FixTrajectory::~FixTrajectory()
{
  if (fp) fclose(fp);
}

int FixTrajectory::setmask()
{
  return END_OF_STEP;
}

// a fix defined later adds its forces at a run's start after this fix's setup has written the
// first frame: said once (dump custom writes after all fixes)
void FixTrajectory::init()
{
  if (domain->triclinic) vf_liggghts::all(lmp, FLERR, "Fix trajectory does not support triclinic boxes");
  if (warned_order) return;
  int k = 0;
  while (k < modify->nfix && modify->fix[k] != this) k++;
  for (k++; k < modify->nfix; k++) {
    if (!(modify->fmask[k] & POST_FORCE)) continue;
    if (comm->me == 0)
      error->warning(FLERR, vf_liggghts::lasting(
          std::string("Fix trajectory ") + id + ": fix " + modify->fix[k]->id + " (" +
          modify->fix[k]->style + ") is defined after it, so a run's first frame is written "
          "before that fix adds its forces; define fix trajectory after the fixes that apply forces"));
    warned_order = 1;
    break;
  }
}

void FixTrajectory::setup(int /*vflag*/)
{
  if (update->ntimestep % nevery == 0) write_frame();
}

void FixTrajectory::end_of_step()
{
  write_frame();
}

void FixTrajectory::write_frame()
{
  if (update->ntimestep == last_step) return;
  last_step = update->ntimestep;
  if (!vf_mpi::frame_text(world, atom, domain, groupbit, (long long) update->ntimestep, cols,
                          digits, mine, all, text))
    return;
  if (fwrite(text.data(), 1, text.size(), fp) != text.size() || fflush(fp) != 0)
    vf_liggghts::one(lmp, FLERR, "Fix trajectory cannot write file " + file + ": " + strerror(errno));
}
