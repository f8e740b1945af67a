/* ----------------------------------------------------------------------
   vortexfiber: fix cfd/drag on LIGGGHTS 3.8.0 (docs/fix_cfd_drag.md, docs/engines.md)

   One-way coupling: every rank reads the field grid and samples it at its own beads (core
   bead_fluid.h), so the loads need no communication and do not depend on the number of ranks.
------------------------------------------------------------------------- */

#include "fix_cfd_drag.h"

#include "liggghts_glue.h"

#include "atom.h"
#include "comm.h"
#include "memory.h"
#include "modify.h"
#include "update.h"

#include "vec3.h"
#include "vf_mpi_fluid.h"

#include <algorithm>
#include <cmath>
#include <mpi.h>
#include <stdexcept>

using namespace LAMMPS_NS;
using namespace FixConst;
using vf_liggghts::num;

namespace {
constexpr int CALLBACK_GROW = 0;

bool offers_fiber(Fix *f)
{
  int da = -1, dl = -1;
  return f->extract("bead_axis", da) && da == 2 && f->extract("bead_length", dl) && dl == 1;
}
}    // namespace

FixCfdDrag::FixCfdDrag(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), law(&vf::drag_laws().get("paper")),
    torque_law(&vf::torque_laws().get("no")), law_set(0), rho_user(-1.0), mu_user(-1.0),
    length_user(-1.0), outside(vf::Outside::ERROR), total_reduced(0), warned_hi(0),
    warned_lo(0), state(NULL)
{
  auto fail = [&](const std::string &m) { vf_liggghts::all(lmp, FLERR, m); };
  if (narg < 4) fail("Illegal fix cfd/drag command: missing argument(s)");
  const std::string file = arg[3];
  auto positive = [&](const std::string &key, const std::string &val) {
    const double v = vf_liggghts::numeric(lmp, FLERR, val.c_str());
    if (v <= 0.0) fail("Fix cfd/drag " + key + " must be > 0, got " + val);
    return v;
  };
  for (int iarg = 4; iarg < narg; iarg += 2) {
    const std::string key = arg[iarg];
    if (iarg + 2 > narg) fail("Illegal fix cfd/drag " + key + " command: missing argument(s)");
    const std::string val = arg[iarg + 1];
    if (key == "drag") {
      law = vf::drag_laws().find(val);
      if (!law) fail("Fix cfd/drag: " + vf::drag_laws().unknown(val));
      law_set = 1;
    } else if (key == "torque") {
      torque_law = vf::torque_laws().find(val);
      if (!torque_law) fail("Fix cfd/drag: " + vf::torque_laws().unknown(val));
    } else if (key == "rho") {
      rho_user = positive(key, val);
    } else if (key == "mu") {
      mu_user = positive(key, val);
    } else if (key == "length") {
      length_user = positive(key, val);
    } else if (key == "outside") {
      if (val == "error") outside = vf::Outside::ERROR;
      else if (val == "still") outside = vf::Outside::STILL;
      else if (val == "free") outside = vf::Outside::FREE;
      else fail("Fix cfd/drag outside must be error, still or free, got " + val);
    } else if (key == "fiber") {
      fiber_id = val;
    } else if (key == "dispersion" || key == "seed" || key == "cl" || key == "lifetime" ||
               key == "crossing") {
      if (key == "dispersion" && val == "no") continue;
      fail("Fix cfd/drag keyword " + key + ": turbulent dispersion is not available on LIGGGHTS "
           "(docs/engines.md); use the LAMMPS engines for it");
    } else {
      fail("Unknown fix cfd/drag keyword " + key);
    }
  }
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    fail("Fix cfd/drag needs per-atom radius, rmass, omega and torque: on LIGGGHTS use "
         "atom_style sphere or hybrid molecular sphere");

  try {
    grid.read_vtk(file);
  } catch (std::exception &e) {
    fail(std::string("Fix cfd/drag: ") + e.what());
  }
  if (!grid.has_density && rho_user < 0.0)
    fail("Fix cfd/drag field file " + file + " has no density array: give keyword rho");
  if (!grid.has_viscosity && mu_user < 0.0)
    fail("Fix cfd/drag field file " + file + " has no viscosity array: give keyword mu");

  vector_flag = 1;
  size_vector = 8;
  global_freq = 1;
  extvector = -1;
  extlist = new int[8]{1, 1, 1, 1, 1, 1, 0, 0};
  peratom_flag = 1;
  size_peratom_cols = NCOL;
  peratom_freq = 1;
  grow_arrays(atom->nmax);
  atom->add_callback(CALLBACK_GROW);
  for (int i = 0; i < atom->nmax; i++)
    for (int k = 0; k < NCOL; k++) state[i][k] = 0.0;

  double lo[3], hi[3];
  grid.bounds(lo, hi);
  vf_liggghts::log(lmp, "fix cfd/drag: field " + file + " with " + num(grid.n[0]) + " x " +
                            num(grid.n[1]) + " x " + num(grid.n[2]) + " points, box (" +
                            num(lo[0]) + " " + num(lo[1]) + " " + num(lo[2]) + ") - (" +
                            num(hi[0]) + " " + num(hi[1]) + " " + num(hi[2]) + ")\n");
}

FixCfdDrag::~FixCfdDrag()
{
  if (modify->find_fix(id) >= 0) atom->delete_callback(id, CALLBACK_GROW);
  memory->destroy(state);
  delete[] extlist;
  extlist = NULL;
}

int FixCfdDrag::setmask()
{
  return POST_FORCE;
}

// the fibers: fixes offering bead_axis and bead_length (fix beadrod), as on LAMMPS
void FixCfdDrag::init()
{
  fibers.clear();
  if (fiber_id == "none") {
  } else if (!fiber_id.empty()) {
    const int k = modify->find_fix(fiber_id.c_str());
    if (k < 0) vf_liggghts::all(lmp, FLERR, "Fix cfd/drag fiber fix ID " + fiber_id + " does not exist");
    if (!offers_fiber(modify->fix[k]))
      vf_liggghts::all(lmp, FLERR, "Fix cfd/drag fiber fix " + fiber_id + " (style " +
                       modify->fix[k]->style + ") does not provide the bead axes and lengths of "
                       "a fiber: name a fix beadrod");
    fibers.push_back({modify->fix[k], NULL, NULL});
  } else {
    for (int k = 0; k < modify->nfix; k++)
      if (modify->fix[k] != this && offers_fiber(modify->fix[k]))
        fibers.push_back({modify->fix[k], NULL, NULL});
  }
  if (!law_set) law = &vf::drag_laws().get(fibers.empty() ? "sphere" : "paper");
  if (fibers.empty() && law->fiber)
    vf_liggghts::all(lmp, FLERR, std::string("Fix cfd/drag drag law ") + law->name + " needs a "
                     "fiber (a fix beadrod, or keyword fiber naming one); without one use drag "
                     "sphere");
  std::string names;
  for (const auto &fb : fibers) names += (names.empty() ? "" : ", ") + std::string(fb.fix->id);
  vf_liggghts::log(lmp, std::string("fix cfd/drag: drag law ") + law->name + ", torque " +
                            torque_law->name + ", fiber fix " +
                            (names.empty() ? std::string("none (beads are spheres)") : names) + "\n");
}

void FixCfdDrag::fetch_fibers()
{
  for (auto &fb : fibers) {
    int dim;
    fb.axis = (double **) fb.fix->extract("bead_axis", dim);
    fb.length = (double *) fb.fix->extract("bead_length", dim);
  }
}

const FixCfdDrag::Fiber *FixCfdDrag::fiber_of(int i) const
{
  for (const auto &fb : fibers)
    if (atom->mask[i] & fb.fix->groupbit) return &fb;
  return NULL;
}

// fiber length per molecule ID: the sum of the lengths its beads carry
void FixCfdDrag::measure_fibers()
{
  fiber_length.clear();
  if (fibers.empty() || length_user > 0.0) return;
  fetch_fibers();
  if (!atom->molecule_flag)
    vf_liggghts::all(lmp, FLERR, "Fix cfd/drag needs molecule IDs to measure fibers: give keyword length");
  int maxmol = 0, maxall = 0;
  for (int i = 0; i < atom->nlocal; i++) maxmol = std::max(maxmol, atom->molecule[i]);
  MPI_Allreduce(&maxmol, &maxall, 1, MPI_INT, MPI_MAX, world);
  std::vector<double> mine(maxall + 1, 0.0);
  fiber_length.assign(maxall + 1, 0.0);
  for (int i = 0; i < atom->nlocal; i++) {
    const Fiber *fb = fiber_of(i);
    if (fb) mine[atom->molecule[i]] += fb->length[i];
  }
  MPI_Allreduce(mine.data(), fiber_length.data(), (int) mine.size(), MPI_DOUBLE, MPI_SUM, world);
}

void FixCfdDrag::setup(int /*vflag*/)
{
  measure_fibers();
  fetch_fibers();
  fluid_loads();
  warn_range();
}

void FixCfdDrag::post_force(int /*vflag*/)
{
  fetch_fibers();
  fluid_loads();
  if (update->ntimestep % WARN_EVERY == 0) warn_range();
}

void FixCfdDrag::post_run()
{
  warn_range();
}

void FixCfdDrag::warn_range()
{
  if (warned_hi && warned_lo) return;
  const bool want[2] = {!warned_hi, !warned_lo};
  bool hit[2];
  double info[2][4];
  vf_mpi::worst_out_of_range(world, tally, want, hit, info);
  for (int side = 0; side < 2; side++) {
    if (!hit[side]) continue;
    if (comm->me == 0) error->warning(FLERR, vf::range_warning(info[side], side == 0).c_str());
    if (side == 0) warned_hi = 1;
    else warned_lo = 1;
  }
  tally.range_checked();
}

void FixCfdDrag::fluid_loads()
{
  double **x = atom->x, **v = atom->v, **f = atom->f;
  double **omega = atom->omega, **torque = atom->torque;
  const double *radius = atom->radius, *rmass = atom->rmass;
  const int *mask = atom->mask;
  const double dt = update->dt;
  tally.start_step();
  const vf::DragLaw *sphere = &vf::drag_laws().get("sphere");

  for (int i = 0; i < atom->nlocal; i++) {
    double *row = state[i];
    for (int k = 0; k < NCOL; k++) row[k] = 0.0;
    if (!(mask[i] & groupbit)) continue;
    vf::FieldSample s;
    bool inside = false;
    const vf::GasAt gas = vf::gas_at(grid, x[i], outside, s, inside);
    if (gas == vf::GasAt::ERROR)
      vf_liggghts::one(lmp, FLERR, "Fix cfd/drag bead " + num(atom->tag[i]) + " at (" +
                       num(x[i][0]) + ", " + num(x[i][1]) + ", " + num(x[i][2]) + ") is " +
                       (inside ? "in a masked (solid) cell" : "outside the domain") +
                       " of field " + grid.path + " at step " +
                       num((long long) update->ntimestep) + ": enlarge the field or use keyword "
                       "outside still/free");
    if (gas == vf::GasAt::FREE) continue;
    const double rho = rho_user > 0.0 ? rho_user : s.rho;
    const double mu = mu_user > 0.0 ? mu_user : s.mu;
    const double D = 2.0 * radius[i];

    double vrel[3], W[3];
    vf::sub3(s.u, v[i], vrel);
    vf::sub3(s.omega, omega[i], W);
    const vf::DragLaw *used = sphere;
    const Fiber *fb = law->fiber ? fiber_of(i) : NULL;
    double F[3] = {0.0, 0.0, 0.0}, M[3] = {0.0, 0.0, 0.0};
    vf::BeadFluidRates rates;
    if (fb && fb->length[i] > 0.0) {    // a bead with no rod is a sphere
      used = law;
      double Lf;
      if (!vf::fiber_length_ok(*law, length_user, atom->molecule[i], fiber_length, D, Lf))
        vf_liggghts::one(lmp, FLERR, vf::fiber_length_error(*law, length_user, atom->molecule[i],
                                                fiber_length, D, atom->tag[i]));
      rates = vf::bead_fluid_load(law, *torque_law, rho, mu, rmass[i], radius[i], vrel, W,
                                  fb->axis[i], fb->length[i], Lf, F, M);
    } else {
      rates = vf::bead_fluid_load(NULL, *torque_law, rho, mu, rmass[i], radius[i], vrel, W,
                                  NULL, 0.0, 0.0, F, M);
    }
    if (!vf::drag_step_ok(dt, rates))
      vf_liggghts::one(lmp, FLERR, vf::drag_step_error(dt, rates, atom->tag[i], rmass[i], D,
                                                       update->ntimestep));
    tally.add(*used, F, M, rates, (double) atom->tag[i], (double) update->ntimestep);
    vf::add3(f[i], F, f[i]);
    if (torque_law->acts) vf::add3(torque[i], M, torque[i]);
    const double Re = rates.Re;
    row[UX] = s.u[0]; row[UY] = s.u[1]; row[UZ] = s.u[2];
    row[RHO] = rho; row[MU] = mu; row[REP] = Re;
    row[OX] = s.omega[0]; row[OY] = s.omega[1]; row[OZ] = s.omega[2];
  }
  total_reduced = 0;
}

double FixCfdDrag::compute_vector(int n)
{
  if (!total_reduced) {
    vf_mpi::fluid_totals(world, tally, total_all);
    total_reduced = 1;
  }
  return total_all[n];
}

void FixCfdDrag::grow_arrays(int nmax)
{
  memory->grow(state, nmax, NCOL, "cfd/drag:state");
  array_atom = state;
}

void FixCfdDrag::copy_arrays(int i, int j, int /*delflag*/)
{
  for (int k = 0; k < NCOL; k++) state[j][k] = state[i][k];
}

double FixCfdDrag::memory_usage()
{
  return (double) atom->nmax * NCOL * sizeof(double) + grid.bytes();
}
