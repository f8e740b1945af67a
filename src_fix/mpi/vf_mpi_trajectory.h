/* -*- c++ -*- ----------------------------------------------------------
   vortexfiber: the part of fix trajectory (docs/fix_trajectory.md) that LAMMPS and LIGGGHTS
   share: a rank's rows (atom ID, then the columns' values) read from the engine's Atom, which
   names its per-atom arrays alike in both, their gather to rank 0 and the frame's text. Header
   only, templated on the engine's Atom and Domain; each adapter compiles it against its
   engine's MPI.
------------------------------------------------------------------------- */

#ifndef VF_MPI_TRAJECTORY_H
#define VF_MPI_TRAJECTORY_H

#include "trajectory_text.h"

#include <mpi.h>
#include <string>
#include <vector>

namespace vf_mpi {

// the column that the atom style lacks, or nullptr
template <class Atom>
const vf::TrajColumn *missing_column(const Atom *atom, const std::vector<const vf::TrajColumn *> &cols)
{
  using F = vf::TrajField;
  for (const vf::TrajColumn *c : cols) {
    const F f = c->field;
    const bool ok = f == F::MOL ? atom->molecule_flag != 0
        : f == F::DIAMETER || f == F::RADIUS ? atom->radius_flag != 0
        : f >= F::OMEGAX && f <= F::OMEGAZ ? atom->omega_flag != 0
        : f >= F::TQX ? atom->torque_flag != 0
                      : true;
    if (!ok) return c;
  }
  return nullptr;
}

template <class Atom> double trajectory_value(const Atom *atom, int i, vf::TrajField f)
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

// rank 0: every rank's rows of the group's atoms (ID, then the columns), in rank order; other
// ranks: empty. mine is this rank's buffer, kept between frames.
template <class Atom>
void gather_rows(MPI_Comm world, const Atom *atom, int groupbit,
                 const std::vector<const vf::TrajColumn *> &cols, std::vector<double> &mine,
                 std::vector<double> &all)
{
  mine.clear();
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    mine.push_back((double) atom->tag[i]);
    for (const vf::TrajColumn *c : cols) mine.push_back(trajectory_value(atom, i, c->field));
  }
  int me, np;
  MPI_Comm_rank(world, &me);
  MPI_Comm_size(world, &np);
  const int n = (int) mine.size();
  std::vector<int> counts(np), displs(np, 0);
  MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, world);
  int total = me == 0 ? counts[0] : 0;
  if (me == 0)
    for (int p = 1; p < np; p++) total += counts[p], displs[p] = displs[p - 1] + counts[p - 1];
  all.resize((size_t) total);
  MPI_Gatherv(mine.data(), n, MPI_DOUBLE, all.data(), counts.data(), displs.data(), MPI_DOUBLE, 0,
              world);
}

// the frame of a step in text on rank 0 (true there; other ranks: false, text untouched): the
// group's rows gathered, the box of the engine's Domain (orthogonal)
template <class Atom, class Domain>
bool frame_text(MPI_Comm world, const Atom *atom, const Domain *domain, int groupbit,
                long long step, const std::vector<const vf::TrajColumn *> &cols, int digits,
                std::vector<double> &mine, std::vector<double> &all, std::string &text)
{
  gather_rows(world, atom, groupbit, cols, mine, all);
  int me;
  MPI_Comm_rank(world, &me);
  if (me != 0) return false;
  std::string bounds[3];
  for (int d = 0; d < 3; d++)
    bounds[d] = vf::trajectory_bound_letters(domain->boundary[d][0], domain->boundary[d][1]);
  vf::trajectory_frame(text, step, all, bounds, domain->boxlo, domain->boxhi, cols, digits);
  return true;
}

}    // namespace vf_mpi

#endif
