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
  for (const vf::TrajColumn *c : cols) {
    const vf::TrajField f = c->field;
    const bool ok = f == vf::TrajField::MOL ? atom->molecule_flag != 0
        : f == vf::TrajField::DIAMETER || f == vf::TrajField::RADIUS ? atom->radius_flag != 0
        : f >= vf::TrajField::OMEGAX && f <= vf::TrajField::OMEGAZ ? atom->omega_flag != 0
        : f >= vf::TrajField::TQX ? atom->torque_flag != 0
                                  : true;
    if (!ok)
      error->all(FLERR, "Fix trajectory column {} needs an atom style that has it", c->name);
  }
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

double FixTrajectory::value(int i, vf::TrajField f) const
{
  using F = vf::TrajField;
  switch (f) {
    case F::ID: return (double) atom->tag[i];
    case F::MOL: return (double) atom->molecule[i];
    case F::TYPE: return (double) atom->type[i];
    case F::MASS: return atom->rmass_flag ? atom->rmass[i] : atom->mass[atom->type[i]];
    case F::DIAMETER: return 2.0 * atom->radius[i];
    case F::RADIUS: return atom->radius[i];
    case F::X: case F::Y: case F::Z: return atom->x[i][(int) f - (int) F::X];
    case F::VX: case F::VY: case F::VZ: return atom->v[i][(int) f - (int) F::VX];
    case F::FX: case F::FY: case F::FZ: return atom->f[i][(int) f - (int) F::FX];
    case F::OMEGAX: case F::OMEGAY: case F::OMEGAZ: return atom->omega[i][(int) f - (int) F::OMEGAX];
    case F::TQX: case F::TQY: case F::TQZ: return atom->torque[i][(int) f - (int) F::TQX];
  }
  return 0.0;
}

void FixTrajectory::write_frame()
{
  if (update->ntimestep == last_step) return;
  last_step = update->ntimestep;
  // rows of this rank: the ID (for the order), then the columns
  const int ncol = (int) cols.size(), width = ncol + 1;
  mine.clear();
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    mine.push_back((double) atom->tag[i]);
    for (const vf::TrajColumn *c : cols) mine.push_back(value(i, c->field));
  }
  const int nmine = (int) mine.size();
  std::vector<int> counts(comm->nprocs), displs(comm->nprocs);
  MPI_Gather(&nmine, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, world);
  int total = 0;
  if (comm->me == 0)
    for (int p = 0; p < comm->nprocs; p++) {
      displs[p] = total;
      total += counts[p];
    }
  all.resize(comm->me == 0 ? (size_t) total : 0);
  MPI_Gatherv(mine.data(), nmine, MPI_DOUBLE, all.data(), counts.data(), displs.data(),
              MPI_DOUBLE, 0, world);
  if (comm->me != 0) return;

  const int nrows = total / width;
  std::vector<double> ids(nrows), rows((size_t) nrows * ncol);
  for (int k = 0; k < nrows; k++) {
    ids[k] = all[(size_t) width * k];
    std::memcpy(&rows[(size_t) ncol * k], &all[(size_t) width * k + 1], sizeof(double) * ncol);
  }
  static const char letter[] = {'p', 'f', 's', 'm'};
  std::string bounds[3];
  for (int d = 0; d < 3; d++)
    bounds[d] = std::string(1, letter[domain->boundary[d][0]]) + letter[domain->boundary[d][1]];
  text.clear();
  vf::trajectory_header(text, (long long) update->ntimestep, nrows, bounds, domain->boxlo,
                        domain->boxhi, cols);
  vf::trajectory_rows(text, rows.data(), vf::order_by_id(ids), cols, digits);
  if (fwrite(text.data(), 1, text.size(), fp) != text.size() || fflush(fp) != 0)
    error->one(FLERR, "Fix trajectory cannot write file {}: {}", file, strerror(errno));
}
