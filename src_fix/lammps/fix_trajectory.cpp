/* ----------------------------------------------------------------------
   vortexfiber: fix trajectory (docs/fix_trajectory.md)
     fix ID group-ID trajectory N file column ... [digits D]
   Every N steps (and at a run's start on a multiple of N) the group's atoms, sorted by ID, as
   dump custom writes them with dump_modify sort id format float %.<D>g: the same bytes. Rank 0
   gathers the rows and writes.
------------------------------------------------------------------------- */

#include "fix_trajectory.h"

#include "atom.h"
#include "lammps_compat.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "modify.h"
#include "update.h"
#include "utils.h"

#include "vf_mpi_trajectory.h"

#include <cerrno>
#include <cstring>
#include <mpi.h>

using namespace LAMMPS_NS;
using namespace FixConst;

FixTrajectory::FixTrajectory(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), fp(nullptr), digits(6), last_step(-1), warned_order(0)
{
  if (narg < 6) vf_lammps::missing_args(FLERR, "fix trajectory", error);
  nevery = utils::inumeric(FLERR, arg[3], false, lmp);
  if (nevery <= 0) error->all(FLERR, "Fix trajectory N must be > 0, got {}", arg[3]);
  file = arg[4];
  for (int iarg = 5; iarg < narg; iarg++) {
    const std::string key = arg[iarg];
    if (key == "digits") {
      if (iarg + 2 > narg) vf_lammps::missing_args(FLERR, "fix trajectory digits", error);
      digits = utils::inumeric(FLERR, arg[++iarg], false, lmp);
      if (digits < 1 || digits > 17)
        error->all(FLERR, "Fix trajectory digits must be 1 to 17, got {}", arg[iarg]);
      continue;
    }
    const vf::TrajColumn *c = vf::trajectory_columns().find(key);
    if (!c) error->all(FLERR, "Fix trajectory: {}", vf::trajectory_columns().unknown(key));
    cols.push_back(c);
  }
  if (cols.empty()) error->all(FLERR, "Fix trajectory needs at least one column");
  if (const vf::TrajColumn *c = vf_mpi::missing_column(atom, cols))
    error->all(FLERR, "Fix trajectory column {} needs an atom style that has it", c->name);
  if (comm->me == 0) {
    fp = fopen(file.c_str(), "w");
    if (!fp) error->one(FLERR, "Fix trajectory cannot open file {}: {}", file, strerror(errno));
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
  if (domain->triclinic) error->all(FLERR, "Fix trajectory does not support triclinic boxes");
  if (warned_order) return;
  bool after = false;
  for (Fix *f : vf_lammps::fix_list(modify)) {
    if (f == this) {
      after = true;
      continue;
    }
    if (after && (f->setmask() & POST_FORCE)) {
      if (comm->me == 0)
        error->warning(FLERR, "Fix trajectory {}: fix {} ({}) is defined after it, so a run's "
                              "first frame is written before that fix adds its forces; define "
                              "fix trajectory after the fixes that apply forces", id, f->id,
                       f->style);
      warned_order = 1;
      break;
    }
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
    error->one(FLERR, "Fix trajectory cannot write file {}: {}", file, strerror(errno));
}
