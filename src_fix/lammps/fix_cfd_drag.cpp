/* ----------------------------------------------------------------------
   vortexfiber: fix cfd/drag (docs/fix_cfd_drag.md)

   One-way coupling (seed section 2.3): the field grid is read once by every rank; each rank
   samples it at its own beads, so forces need no communication and do not depend on the
   number of ranks.
------------------------------------------------------------------------- */

#include "fix_cfd_drag.h"

#include "atom.h"
#include "lammps_compat.h"
#include "comm.h"
#include "error.h"
#include "memory.h"
#include "modify.h"
#include "update.h"
#include "utils.h"

#include "bead_fluid.h"
#include "vf_mpi_fluid.h"
#include "vec3.h"

#include <algorithm>
#include <cmath>
#include <mpi.h>
#include <stdexcept>

using namespace LAMMPS_NS;
using namespace FixConst;

/* ---------------------------------------------------------------------- */

FixCfdDrag::FixCfdDrag(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), law(&vf::drag_laws().get("paper")),
    torque_law(&vf::torque_laws().get("no")), law_set(0),
    rho_user(-1.0), mu_user(-1.0), length_user(-1.0), outside(vf::Outside::ERROR), lone_logged(0),
    total_reduced(0), warned_hi(0), warned_lo(0), state(nullptr), ncol(NCOL), drw_on(0),
    eddy(nullptr), warned_drw(0)
{
  if (narg < 4) vf_lammps::missing_args(FLERR, "fix cfd/drag", error);
  const std::string file = arg[3];

  int iarg = 4;
  int seed_set = 0, drw_sub = 0;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (iarg + 2 > narg) vf_lammps::missing_args(FLERR, "fix cfd/drag " + key, error);
    const std::string val = arg[iarg + 1];
    if (key == "drag") {
      law = vf::drag_laws().find(val);
      if (!law) error->all(FLERR, "Fix cfd/drag: {}", vf::drag_laws().unknown(val));
      law_set = 1;
    } else if (key == "torque") {
      torque_law = vf::torque_laws().find(val);
      if (!torque_law) error->all(FLERR, "Fix cfd/drag: {}", vf::torque_laws().unknown(val));
    } else if (key == "rho") {
      rho_user = utils::numeric(FLERR, val.c_str(), false, lmp);
      if (rho_user <= 0.0) error->all(FLERR, "Fix cfd/drag rho must be > 0, got {}", val);
    } else if (key == "mu") {
      mu_user = utils::numeric(FLERR, val.c_str(), false, lmp);
      if (mu_user <= 0.0) error->all(FLERR, "Fix cfd/drag mu must be > 0, got {}", val);
    } else if (key == "length") {
      length_user = utils::numeric(FLERR, val.c_str(), false, lmp);
      if (length_user <= 0.0) error->all(FLERR, "Fix cfd/drag length must be > 0, got {}", val);
    } else if (key == "outside") {
      if (val == "error") outside = vf::Outside::ERROR;
      else if (val == "still") outside = vf::Outside::STILL;
      else if (val == "free") outside = vf::Outside::FREE;
      else error->all(FLERR, "Fix cfd/drag outside must be error, still or free, got {}", val);
    } else if (key == "fiber") {
      fiber_id = val;
    } else if (key == "dispersion") {
      if (val == "drw") drw_on = 1;
      else if (val == "no") drw_on = 0;
      else error->all(FLERR, "Fix cfd/drag dispersion must be drw or no, got {}", val);
    } else if (key == "seed") {
      const bigint sd = utils::bnumeric(FLERR, val.c_str(), false, lmp);
      if (sd <= 0) error->all(FLERR, "Fix cfd/drag seed must be a positive integer, got {}", val);
      drw.seed = (uint64_t) sd;
      seed_set = 1;
      drw_sub = 1;
    } else if (key == "cl") {
      drw.c_l = utils::numeric(FLERR, val.c_str(), false, lmp);
      if (drw.c_l <= 0.0) error->all(FLERR, "Fix cfd/drag cl must be > 0, got {}", val);
      drw_sub = 1;
    } else if (key == "lifetime") {
      if (val == "constant") drw.lifetime = vf::EddyLifetime::CONSTANT;
      else if (val == "random") drw.lifetime = vf::EddyLifetime::RANDOM;
      else error->all(FLERR, "Fix cfd/drag lifetime must be constant or random, got {}", val);
      drw_sub = 1;
    } else if (key == "crossing") {
      drw.crossing = vf_lammps::logical(FLERR, val, lmp) != 0;
      drw_sub = 1;
    } else {
      error->all(FLERR, "Unknown fix cfd/drag keyword {}", key);
    }
    iarg += 2;
  }

  if (drw_sub && !drw_on)
    error->all(FLERR, "Fix cfd/drag keywords seed, cl, lifetime and crossing need dispersion drw");
  if (drw_on && !seed_set)
    error->all(FLERR, "Fix cfd/drag dispersion drw needs keyword seed (a positive integer)");

  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR, "Fix cfd/drag needs per-atom radius, rmass, omega and torque: use "
                      "atom_style bpm/sphere or sphere");

  // every rank reads the grid (one-way coupling: the field never changes)
  grid.keep_turbulence = drw_on != 0;
  try {
    grid.read_vtk(file);
    if (drw_on) grid.check_turbulence();
  } catch (std::exception &e) {
    error->all(FLERR, "Fix cfd/drag: {}{}", e.what(),
               drw_on ? " (needed by keyword dispersion drw)" : "");
  }
  if (!grid.has_density && rho_user < 0.0)
    error->all(FLERR, "Fix cfd/drag field file {} has no density array: give keyword rho", file);
  if (!grid.has_viscosity && mu_user < 0.0)
    error->all(FLERR, "Fix cfd/drag field file {} has no viscosity array: give keyword mu", file);

  vector_flag = 1;
  size_vector = 8;
  global_freq = 1;
  extvector = -1;    // force and torque totals extensive, largest Re_p and smallest tau intensive
  extlist = new int[8]{1, 1, 1, 1, 1, 1, 0, 0};
  ncol = drw_on ? NCOL_DRW : NCOL;
  peratom_flag = 1;
  size_peratom_cols = ncol;
  peratom_freq = 1;
  restart_peratom = drw_on;

  grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  if (drw_on) atom->add_callback(Atom::RESTART);
  for (int i = 0; i < atom->nmax; i++) {
    for (int k = 0; k < ncol; k++) state[i][k] = 0.0;
    if (drw_on) set_arrays(i);
  }

  if (comm->me == 0) {
    double lo[3], hi[3];
    grid.bounds(lo, hi);
    utils::logmesg(lmp, "fix cfd/drag: field {} with {} x {} x {} points, box ({} {} {}) - ({} {} "
                        "{}); density {}, viscosity {}, omega {}, mask {}\n", file, grid.n[0],
                   grid.n[1], grid.n[2], lo[0], lo[1], lo[2], hi[0], hi[1], hi[2],
                   rho_user > 0 ? "keyword" : "field", mu_user > 0 ? "keyword" : "field",
                   grid.has_omega ? "yes" : "no", grid.has_mask ? "yes" : "no (all fluid)");
    if (drw_on)
      utils::logmesg(lmp, "fix cfd/drag: turbulent dispersion drw, seed {}, C_L {}, eddy "
                          "lifetime {}, crossing time {}\n", drw.seed, drw.c_l,
                     drw.lifetime == vf::EddyLifetime::CONSTANT ? "constant 2 T_L"
                                                                 : "random -T_L ln(r)",
                     drw.crossing ? "yes" : "no");
  }
}

/* ---------------------------------------------------------------------- */

FixCfdDrag::~FixCfdDrag()
{
  if (vf_lammps::fix_by_id(modify, id)) {
    atom->delete_callback(id, Atom::GROW);
    if (drw_on) atom->delete_callback(id, Atom::RESTART);
  }
  memory->destroy(state);
  memory->destroy(eddy);
  delete[] extlist;
  extlist = nullptr;
}

int FixCfdDrag::setmask()
{
  return POST_FORCE;
}

/* ---------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   The fibers come from fixes that offer, through Fix::extract, a per-atom unit tangent
   "bead_axis" (array, 3 columns) and a per-atom carried fiber length "bead_length" (vector):
   fix beadrod does (docs/fix_beadrod.md, "Interface for other fixes"). Keyword fiber names
   one such fix; by default every fix that offers both is used (a bead belongs to one).
------------------------------------------------------------------------- */

namespace {
bool offers_fiber(Fix *f)
{
  int da = -1, dl = -1;
  return f->extract("bead_axis", da) && da == 2 && f->extract("bead_length", dl) && dl == 1;
}
}    // namespace

void FixCfdDrag::init()
{
  fibers.clear();
  if (fiber_id == "none") {
    // beads are spheres
  } else if (!fiber_id.empty()) {
    Fix *f = vf_lammps::fix_by_id(modify, fiber_id);
    if (!f) error->all(FLERR, "Fix cfd/drag fiber fix ID {} does not exist", fiber_id);
    if (!offers_fiber(f))
      error->all(FLERR, "Fix cfd/drag fiber fix {} (style {}) does not provide the bead axes "
                        "and lengths of a fiber (Fix::extract bead_axis and bead_length): name "
                        "a fix beadrod", fiber_id, f->style);
    fibers.push_back({f, nullptr, nullptr});
  } else {
    for (auto *f : vf_lammps::fix_list(modify))
      if (f != this && offers_fiber(f)) fibers.push_back({f, nullptr, nullptr});
  }
  if (!law_set) law = &vf::drag_laws().get(fibers.empty() ? "sphere" : "paper");
  if (fibers.empty() && law->fiber)
    error->all(FLERR, "Fix cfd/drag drag law {} needs a fiber (a fix beadrod, or keyword "
                      "fiber naming one) for the bead axes and lengths; without one use drag "
                      "sphere", law->name);
  std::string names;
  for (const auto &fb : fibers) names += (names.empty() ? "" : ", ") + std::string(fb.fix->id);
  if (comm->me == 0)
    utils::logmesg(lmp, "fix cfd/drag: drag law {}, torque {}, fiber fix {}\n", law->name,
                   torque_law->name, names.empty() ? "none (beads are spheres)" : names);
}

// the per-atom arrays of the fiber fixes, as they are now (they move when atoms are added)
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
  return nullptr;
}

/* ----------------------------------------------------------------------
   fiber length per molecule ID: the sum of the lengths the beads carry (for the slender-body
   logarithm ln(L_f / D) of the stokes laws)
------------------------------------------------------------------------- */

void FixCfdDrag::measure_fibers()
{
  fiber_length.clear();
  if (fibers.empty()) return;
  fetch_fibers();
  // beads of a fiber fix's group with no rod (created after it, or cut off): sphere drag
  bigint lone = 0, lone_all = 0;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    const Fiber *fb = fiber_of(i);
    if (fb && fb->length[i] <= 0.0) lone++;
  }
  MPI_Allreduce(&lone, &lone_all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (lone_all != lone_logged && comm->me == 0 && law->fiber)
    utils::logmesg(lmp, "fix cfd/drag: {} beads of the fiber groups carry no rod (not bonded "
                        "into a fiber): they get the sphere drag\n", lone_all);
  lone_logged = lone_all;
  if (length_user > 0.0) return;
  if (!atom->molecule_flag)
    error->all(FLERR, "Fix cfd/drag needs molecule IDs to measure fibers: give keyword length");
  const int nlocal = atom->nlocal;
  tagint maxmol = 0, maxall = 0;
  for (int i = 0; i < nlocal; i++) maxmol = std::max(maxmol, atom->molecule[i]);
  MPI_Allreduce(&maxmol, &maxall, 1, MPI_LMP_TAGINT, MPI_MAX, world);
  std::vector<double> mine(maxall + 1, 0.0);
  fiber_length.assign(maxall + 1, 0.0);
  for (int i = 0; i < nlocal; i++) {
    const Fiber *fb = fiber_of(i);
    if (fb) mine[atom->molecule[i]] += fb->length[i];
  }
  MPI_Allreduce(mine.data(), fiber_length.data(), (int) mine.size(), MPI_DOUBLE, MPI_SUM, world);
}

void FixCfdDrag::setup(int /*vflag*/)
{
  measure_fibers();
  fluid_loads(false);    // the eddies' clocks do not run at setup (run 0, restarts)
  warn_range();
}

void FixCfdDrag::post_force(int /*vflag*/)
{
  fetch_fibers();
  fluid_loads(true);
  if (update->ntimestep % WARN_EVERY == 0) warn_range();
}

void FixCfdDrag::post_run()
{
  warn_range();
}

/* ----------------------------------------------------------------------
   warn once (per side) when a bead's Re_p leaves the stated range of the law applied to it;
   the worst bead of all ranks is reported by rank 0
------------------------------------------------------------------------- */

void FixCfdDrag::warn_range()
{
  if (warned_hi && warned_lo) return;
  const bool want[2] = {!warned_hi, !warned_lo};
  bool hit[2];
  double info[2][4];
  vf_mpi::worst_out_of_range(world, tally, want, hit, info);
  for (int side = 0; side < 2; side++) {
    if (!hit[side]) continue;
    if (comm->me == 0) error->warning(FLERR, vf::range_warning(info[side], side == 0));
    if (side == 0) warned_hi = 1;
    else warned_lo = 1;
  }
  tally.range_checked();
}

/* ---------------------------------------------------------------------- */

void FixCfdDrag::fluid_loads(bool advance)
{
  const int nlocal = atom->nlocal;
  double **x = atom->x, **v = atom->v, **f = atom->f;
  double **omega = atom->omega, **torque = atom->torque;
  const double *radius = atom->radius;
  const int *mask = atom->mask;
  const double *rmass = atom->rmass;
  const double dt = update->dt;
  tally.start_step();

  double drw_short[4] = {0.0, 0.0, 0.0, 0.0};    // an eddy shorter than dt: tag, T_L, time, k
  const vf::DragLaw *sphere = &vf::drag_laws().get("sphere");    // beads without a rod

  for (int i = 0; i < nlocal; i++) {
    double *row = state[i];
    if (!(mask[i] & groupbit)) {
      for (int k = 0; k < ncol; k++) row[k] = 0.0;
      continue;
    }

    vf::FieldSample s;
    bool inside = false;
    const vf::GasAt gas = vf::gas_at(grid, x[i], outside, s, inside);
    const bool fluid = gas == vf::GasAt::FLUID;
    if (gas == vf::GasAt::ERROR)
      error->one(FLERR, "Fix cfd/drag bead {} at ({}, {}, {}) is {} of field {} at step {}: "
                        "enlarge the field or use keyword outside still/free", atom->tag[i],
                 x[i][0], x[i][1], x[i][2], inside ? "in a masked (solid) cell" : "outside the domain",
                 grid.path, update->ntimestep);
    if (gas == vf::GasAt::FREE) {
      for (int k = 0; k < ncol; k++) row[k] = 0.0;
      if (drw_on) for (int k = 0; k < NEDDY; k++) eddy[i][k] = k == EIDX ? eddy[i][k] : 0.0;
      continue;
    }
    const double rho = rho_user > 0.0 ? rho_user : s.rho;
    const double mu = mu_user > 0.0 ? mu_user : s.mu;
    const double D = 2.0 * radius[i];

    // turbulent dispersion (docs/fix_cfd_drag.md): the bead sees u + u' of its current eddy;
    // a new eddy starts when the interaction time of the last one has run out
    double up[3] = {0.0, 0.0, 0.0};
    bool fresh = false;
    double life = 0.0;
    if (drw_on) {
      double *e = eddy[i];
      if (!fluid) {
        e[EREM] = 0.0;    // outside the fluid: no fluctuation; a new eddy on return
        e[EUX] = e[EUY] = e[EUZ] = 0.0;
      } else {
        if (advance) e[EREM] -= dt;
        fresh = e[EIDX] == 0.0 || e[EREM] <= 0.0;
        if (fresh) {
          // carry the overshoot of the last eddy past the step, at most one step
          e[EREM] = e[EIDX] == 0.0 ? 0.0 : std::max(e[EREM], -dt);
          e[EIDX] += 1.0;
          const auto n = (uint64_t) e[EIDX];
          vf::drw_fluctuation(drw, (uint64_t) atom->tag[i], n, s.k, &e[EUX]);
          life = vf::drw_lifetime(drw, (uint64_t) atom->tag[i], n, s.k, s.eps);
        }
        for (int d = 0; d < 3; d++) up[d] = e[EUX + d];
      }
    }

    double vrel[3], W[3];
    vf::sub3(s.u, v[i], vrel);    // seed eq. 25: V_rel = V_i - V_p,i
    if (drw_on) vf::add3(vrel, up, vrel);    // with the eddy's fluctuation
    vf::sub3(s.omega, omega[i], W);    // seed eq. 30: W = omega_i - omega_p,i
    const vf::DragLaw *used = sphere;
    const Fiber *fb = law->fiber ? fiber_of(i) : nullptr;
    double F[3] = {0.0, 0.0, 0.0}, M[3] = {0.0, 0.0, 0.0};
    vf::BeadFluidRates rates;
    if (fb && fb->length[i] > 0.0) {    // a bead with no rod is a sphere
      used = law;
      double Lf;
      if (!vf::fiber_length_ok(*law, length_user, atom->molecule[i], fiber_length, D, Lf))
        error->one(FLERR, vf::fiber_length_error(*law, length_user, atom->molecule[i],
                                                fiber_length, D, atom->tag[i]));
      rates = vf::bead_fluid_load(law, *torque_law, rho, mu, rmass[i], radius[i], vrel, W,
                                  fb->axis[i], fb->length[i], Lf, F, M);
    } else {
      rates = vf::bead_fluid_load(nullptr, *torque_law, rho, mu, rmass[i], radius[i], vrel, W,
                                  nullptr, 0.0, 0.0, F, M);
    }
    if (!vf::drag_step_ok(dt, rates))
      error->one(FLERR, vf::drag_step_error(dt, rates, atom->tag[i], rmass[i], D,
                                            update->ntimestep));

    if (fresh) {
      // the interaction time: the eddy lifetime, or the crossing time if shorter
      // tau_p = m |V_rel| / |F|: the bead's (secant) drag relaxation time, as if free
      const double vr = vf::len3(vrel), fm = vf::len3(F);
      const double tau_p = fm > 0.0 ? rmass[i] * vr / fm : INFINITY;
      const double tc = vf::drw_crossing_time(drw, s.k, s.eps, tau_p, vr);
      life = std::min(life, tc);
      eddy[i][EREM] += life;
      const double tl = vf::drw_time_scale(drw, s.k, s.eps);
      if (s.k > 0.0 && std::min(tl, tc) < dt && !warned_drw && drw_short[0] == 0.0) {
        drw_short[0] = (double) atom->tag[i];
        drw_short[1] = tl;
        drw_short[2] = tc;
        drw_short[3] = s.k;
      }
    }

    tally.add(*used, F, M, rates, (double) atom->tag[i], (double) update->ntimestep);
    vf::add3(f[i], F, f[i]);
    if (torque_law->acts) vf::add3(torque[i], M, torque[i]);
    const double Re = rates.Re;
    row[UX] = s.u[0]; row[UY] = s.u[1]; row[UZ] = s.u[2];
    row[RHO] = rho; row[MU] = mu; row[REP] = Re;
    row[OX] = s.omega[0]; row[OY] = s.omega[1]; row[OZ] = s.omega[2];
    if (drw_on) { row[UPX] = up[0]; row[UPY] = up[1]; row[UPZ] = up[2]; }
  }
  total_reduced = 0;

  if (drw_on && !warned_drw) {
    // warn once when an eddy is shorter than the step: the walk is not resolved there
    struct { double v; int rank; } mine = {drw_short[0], comm->me}, all;
    MPI_Allreduce(&mine, &all, 1, MPI_DOUBLE_INT, MPI_MAXLOC, world);
    if (all.v > 0.0) {
      MPI_Bcast(drw_short, 4, MPI_DOUBLE, all.rank, world);
      if (comm->me == 0)
        error->warning(FLERR, "Fix cfd/drag dispersion: bead {} at step {} has T_L = {:.6g} s "
                              "(k = {:.6g} m^2/s^2) and crossing time {:.6g} s, shorter than "
                              "the time step {:.6g} s: its eddies are held for one step, the "
                              "random walk is not resolved there (warned once)",
                       (tagint) drw_short[0], update->ntimestep, drw_short[1], drw_short[3],
                       drw_short[2], dt);
      warned_drw = 1;
    }
  }
}

/* ---------------------------------------------------------------------- */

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
  memory->grow(state, nmax, ncol, "cfd/drag:state");
  array_atom = state;
  if (drw_on) memory->grow(eddy, nmax, NEDDY, "cfd/drag:eddy");
}

void FixCfdDrag::copy_arrays(int i, int j, int /*delflag*/)
{
  for (int k = 0; k < ncol; k++) state[j][k] = state[i][k];
  if (drw_on)
    for (int k = 0; k < NEDDY; k++) eddy[j][k] = eddy[i][k];
}

// a new atom has no eddy yet: it draws eddy 1 at its first evaluation
void FixCfdDrag::set_arrays(int i)
{
  if (!drw_on) return;
  for (int k = 0; k < NEDDY; k++) eddy[i][k] = 0.0;
}

/* ----------------------------------------------------------------------
   the eddy state travels with its atom (exchange) and goes into restart files; without
   dispersion the fix has no per-atom state to keep (state[] is refreshed every step)
------------------------------------------------------------------------- */

int FixCfdDrag::pack_exchange(int i, double *buf)
{
  if (!drw_on) return 0;
  for (int k = 0; k < NEDDY; k++) buf[k] = eddy[i][k];
  return NEDDY;
}

int FixCfdDrag::unpack_exchange(int nlocal, double *buf)
{
  if (!drw_on) return 0;
  for (int k = 0; k < NEDDY; k++) eddy[nlocal][k] = buf[k];
  return NEDDY;
}

// per-atom restart: buf[0] = number of values including itself, then the eddy state
int FixCfdDrag::pack_restart(int i, double *buf)
{
  buf[0] = NEDDY + 1;
  for (int k = 0; k < NEDDY; k++) buf[1 + k] = eddy[i][k];
  return NEDDY + 1;
}

void FixCfdDrag::unpack_restart(int nlocal, int nth)
{
  double *extra = atom->extra[nlocal];
  int m = 0;
  for (int k = 0; k < nth; k++) m += (int) extra[m];    // skip the values of earlier fixes
  const int nval = (int) extra[m] - 1;
  if (nval != NEDDY)
    error->one(FLERR, "Fix cfd/drag: restart file holds {} per-atom values, dispersion needs {}",
               nval, (int) NEDDY);
  for (int k = 0; k < NEDDY; k++) eddy[nlocal][k] = extra[m + 1 + k];
}

int FixCfdDrag::size_restart(int /*nlocal*/)
{
  return NEDDY + 1;
}

int FixCfdDrag::maxsize_restart()
{
  return NEDDY + 1;
}

double FixCfdDrag::memory_usage()
{
  return (double) atom->nmax * (ncol + (drw_on ? NEDDY : 0)) * sizeof(double) + grid.bytes();
}
