/* ----------------------------------------------------------------------
   vortexfiber: fix wall/mesh (docs/fix_wall_mesh.md)

   Every rank holds the whole mesh (walls are small next to the fluid grid) and handles its own
   beads, so no communication is needed except for the impact tallies. Impulse model: after
   the position update, each bead's straight motion over the step, x - dt v -> x, is swept
   against the triangles near it; at the first touch the bead is put at the contact point, the
   impact changes v and omega, and the rest of the step is swept again with the new velocity.
   No bead can cross a wall, whatever its speed and time step. Hertz model: a spring-dashpot
   force on the nearest feature in post_force, with the same sweep on a smaller hard core.

   Rods (the bonds between beads, rods yes): a capsule per rod against the open and convex
   triangle edges, swept after the beads (rod_contacts: two colours, ghost beads through
   forward/reverse comm), with the bead laws at the contact point (vf::rod_impact); with model
   hertz also a spring-dashpot on the rod in post_force (rod_forces).

   Moving walls (move linear|rotate, vf::WallMotion): the mesh stays in its body frame; the beads
   are taken into it around each sweep and force evaluation (step_to_body, instant_to_body).

   Restart: the tallies and the walls' time (restart_global) and, per bead, the hertz contact's
   impact speed and the last contact force (restart_peratom), so that a run split by
   write_restart/read_restart follows the same trajectory as an uninterrupted one.
------------------------------------------------------------------------- */

#include "fix_wall_mesh.h"

#include "atom.h"
#include "lammps_compat.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "memory.h"
#include "modify.h"
#include "neighbor.h"
#include "update.h"
#include "utils.h"

#include "vec3.h"
#include "wall_pass.h"
#include "../mpi/vf_mpi_wall.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <mpi.h>

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {
// the contact code's messages by LAMMPS's error calls
struct Report : vf::WallReport {
  Error *error;
  explicit Report(Error *e) : error(e) {}
  void warning(const std::string &msg) override { error->warning(FLERR, msg); }
  void one(const std::string &msg) override { error->one(FLERR, msg); }
};
}    // namespace

// the rod passes' engine side (vf::WallEngine): comm, the maximum over the ranks, partners
class FixWallMesh::Engine final : public vf::WallEngine {
 public:
  explicit Engine(FixWallMesh *f) : fix(f) {}
  void forward() override { vf_lammps::forward_comm(fix->comm, fix); }
  void reverse() override { vf_lammps::reverse_comm(fix->comm, fix); }
  int max_all(int n) override { return vf_mpi::max_all(fix->world, fix->comm->nprocs, n); }
  int partner(int i, int m) override { return fix->partner(i, m); }

 private:
  FixWallMesh *fix;
};

/* ---------------------------------------------------------------------- */

FixWallMesh::FixWallMesh(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), startcheck(1), scale(1.0), rmax(0.0), index_built(0), rods(1),
    rods_active(0), nmax_v(0), vimpact(nullptr), fcache(nullptr), nmax_rod(0), xleg(nullptr),
    legtau(nullptr), dbuf(nullptr), rodmoved(nullptr), rodstate(nullptr), nmax_c(0),
    usecache(1), ccount(nullptr), clist(nullptr), cdist(nullptr), cref(nullptr), rodclear(nullptr), travel(nullptr),
    wall_time(0.0), nmax_f(0), fsave(nullptr)
{
  if (narg < 4) vf_lammps::missing_args(FLERR, "fix wall/mesh", error);

  int iarg = 3;
  std::vector<std::string> &files = contacts.files;
  vf::ImpactMaterial &mat = contacts.mat;
  double &core = contacts.core;
  while (iarg < narg && vf::is_stl_name(arg[iarg])) files.emplace_back(arg[iarg++]);
  if (files.empty())
    error->all(FLERR, "Fix wall/mesh needs at least one STL file (*.stl), got {}", arg[3]);

  auto num = [&](int k) { return utils::numeric(FLERR, arg[k], false, lmp); };
  auto positive = [&](const std::string &what, int k) {
    const double x = num(k);
    if (!(x > 0.0)) error->all(FLERR, "Fix wall/mesh {} must be > 0, got {}", what, arg[k]);
    return x;
  };
  auto poisson = [&](const std::string &what, int k) {
    const double x = num(k);
    if (x <= -1.0 || x > 0.5)
      error->all(FLERR, "Fix wall/mesh {} Poisson's ratio must be in (-1, 0.5], got {}", what,
                 arg[k]);
    return x;
  };

  std::string move;          // keyword move: linear or rotate, with its numbers (fix units)
  double mv[7] = {0, 0, 0, 0, 0, 0, 0};
  while (iarg < narg) {
    const std::string key = arg[iarg];
    auto need = [&](int n) {
      if (iarg + n >= narg) vf_lammps::missing_args(FLERR, "fix wall/mesh " + key, error);
    };
    if (key == "units") {
      need(1);
      const std::string u = arg[iarg + 1];
      if (u == "m") scale = 1.0;
      else if (u == "mm") scale = 1e-3;
      else if (u == "um") scale = 1e-6;
      else error->all(FLERR, "Fix wall/mesh units must be m, mm or um, got {}", u);
      iarg += 2;
    } else if (key == "model") {
      need(1);
      const vf::WallModel *m = vf::wall_models().find(arg[iarg + 1]);
      if (!m) error->all(FLERR, "Fix wall/mesh: {}", vf::wall_models().unknown(arg[iarg + 1]));
      contacts.hertz = m->contact == vf::WallContact::HERTZ;
      iarg += 2;
    } else if (key == "wall") {
      need(2);
      mat.E_wall = positive("wall Young's modulus", iarg + 1);
      mat.nu_wall = poisson("wall", iarg + 2);
      iarg += 3;
    } else if (key == "bead") {
      need(4);
      mat.E_bead = positive("bead Young's modulus", iarg + 1);
      mat.nu_bead = poisson("bead", iarg + 2);
      mat.yield = positive("bead yield strength", iarg + 3);
      mat.rho = positive("bead density", iarg + 4);
      iarg += 5;
    } else if (key == "friction") {
      need(1);
      mat.friction = num(iarg + 1);
      if (mat.friction < 0.0)
        error->all(FLERR, "Fix wall/mesh friction must be >= 0, got {}", arg[iarg + 1]);
      iarg += 2;
    } else if (key == "vy") {
      need(1);
      const std::string m = arg[iarg + 1];
      if (m == "sphere") contacts.vy_mass = false;
      else if (m == "mass") contacts.vy_mass = true;
      else error->all(FLERR, "Fix wall/mesh vy must be sphere or mass, got {}", m);
      iarg += 2;
    } else if (key == "core") {
      need(1);
      core = num(iarg + 1);
      if (core <= 0.0 || core >= 1.0)
        error->all(FLERR, "Fix wall/mesh core must be in (0, 1), got {}", arg[iarg + 1]);
      iarg += 2;
    } else if (key == "rods") {
      need(1);
      rods = vf_lammps::logical(FLERR, arg[iarg + 1], lmp);
      iarg += 2;
    } else if (key == "cache") {
      need(1);
      usecache = vf_lammps::logical(FLERR, arg[iarg + 1], lmp);
      iarg += 2;
    } else if (key == "check") {
      need(1);
      startcheck = vf_lammps::logical(FLERR, arg[iarg + 1], lmp);
      iarg += 2;
    } else if (key == "move") {
      need(1);
      if (!move.empty()) error->all(FLERR, "Fix wall/mesh keyword move is given twice");
      move = arg[iarg + 1];
      if (move == "linear") {
        if (iarg + 4 >= narg) vf_lammps::missing_args(FLERR, "fix wall/mesh move linear", error);
        for (int k = 0; k < 3; k++) mv[k] = num(iarg + 2 + k);
        iarg += 5;
      } else if (move == "rotate") {
        if (iarg + 9 >= narg) vf_lammps::missing_args(FLERR, "fix wall/mesh move rotate", error);
        for (int k = 0; k < 6; k++) mv[k] = num(iarg + 2 + k);
        if (strcmp(arg[iarg + 8], "period") != 0)
          error->all(FLERR, "Fix wall/mesh move rotate needs 'period T' after the origin and the "
                            "axis, got {}", arg[iarg + 8]);
        mv[6] = num(iarg + 9);
        iarg += 10;
      } else {
        error->all(FLERR, "Fix wall/mesh move must be linear or rotate, got {}", move);
      }
    } else {
      error->all(FLERR, "Unknown fix wall/mesh keyword {}", key);
    }
  }

  // lengths in the fix's units (velocity: units/s)
  try {
    if (move == "linear") {
      const double v[3] = {mv[0] * scale, mv[1] * scale, mv[2] * scale};
      motion = vf::WallMotion::linear(v);
    } else if (move == "rotate") {
      const double o[3] = {mv[0] * scale, mv[1] * scale, mv[2] * scale};
      motion = vf::WallMotion::rotate(o, &mv[3], mv[6]);
    }
  } catch (std::exception &e) {
    error->all(FLERR, "Fix wall/mesh {}", e.what());
  }
  motion.rotation(0.0, frame_R);
  step_t0 = 0.0;

  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR, "Fix wall/mesh needs per-atom radius, rmass, omega and torque: "
                      "use atom_style sphere or bpm/sphere");

  // every rank reads every file, so a bad file stops all ranks with the same message
  std::vector<vf::Triangle> tri;
  for (size_t w = 0; w < files.size(); w++) {
    try {
      auto t = vf::read_stl(files[w], scale, (int) w);
      const int nopen = vf::check_mesh(t, files[w]);
      if (comm->me == 0)
        utils::logmesg(lmp, "fix wall/mesh: {} triangles from {} ({} open edges)\n", t.size(),
                       files[w], nopen);
      tri.insert(tri.end(), t.begin(), t.end());
    } catch (std::exception &e) {
      error->all(FLERR, "Fix wall/mesh: {}", e.what());
    }
  }

  walls.set_mesh(std::move(tri));
  walls.rfac = hertz() ? core : 1.0;
  walls.friction = mat.friction;
  walls.usecache = usecache != 0;

  // E*, V_y, the damping table; per wall: impacts and impulse (x, y, z); then the rod impacts
  contacts.init();

  scalar_flag = 1;
  vector_flag = 1;
  // then the walls' time and travel (intensive)
  size_vector = 4 * (int) files.size() + 3;
  global_freq = 1;
  extscalar = 1;
  extvector = -1;
  extlist = new int[size_vector];
  for (int k = 0; k < size_vector; k++) extlist[k] = k < size_vector - 2 ? 1 : 0;
  peratom_flag = 1;    // per bead: impact speed of its current hertz contact (0 = none)
  size_peratom_cols = 0;
  peratom_freq = 1;
  restart_global = 1;
  restart_peratom = 1;
  create_attribute = 1;    // beads made later (create_atoms, ...) start with no contact
  maxexchange = 2 + NCACHE + RSLOTS * NRS;
  comm_forward = 15;        // rods: x, leg start, v, omega, leg fraction, changed, travel
  comm_reverse = NDBUF;     // rods: the rod pass's changes

  grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
}

/* ---------------------------------------------------------------------- */

FixWallMesh::~FixWallMesh()
{
  if (vf_lammps::fix_by_id(modify, id)) {
    atom->delete_callback(id, Atom::GROW);
    atom->delete_callback(id, Atom::RESTART);
  }
  memory->destroy(vimpact);
  memory->destroy(fcache);
  memory->destroy(xleg);
  memory->destroy(legtau);
  memory->destroy(dbuf);
  memory->destroy(rodmoved);
  memory->destroy(rodstate);
  memory->destroy(ccount);
  memory->destroy(clist);
  memory->destroy(cdist);
  memory->destroy(cref);
  memory->destroy(rodclear);
  memory->destroy(travel);
  memory->destroy(fsave);
  delete[] extlist;
}

/* ---------------------------------------------------------------------- */

int FixWallMesh::setmask()
{
  int mask = POST_INTEGRATE;
  if (hertz()) mask |= POST_FORCE;
  return mask;
}

/* ---------------------------------------------------------------------- */

void FixWallMesh::init()
{
  if (utils::strmatch(update->integrate_style, "^respa"))
    error->all(FLERR, "Fix wall/mesh does not support run_style respa");
  // rods exist only with bonds: the atom style must have them
  rods_active = rods && atom->molecular == Atom::MOLECULAR && atom->num_bond && atom->bond_atom;
  if (rods_active && domain->triclinic)
    error->all(FLERR, "Fix wall/mesh rod contact does not support triclinic boxes: use rods no");
  // a ghost bead's body-frame position is its owner's plus the box shift, which a turning
  // frame does not keep
  if (rods_active && motion.rotating() &&
      (domain->xperiodic || domain->yperiodic || domain->zperiodic))
    error->all(FLERR, "Fix wall/mesh move rotate with rod contact does not support periodic "
                      "boxes: use boundary f or s, or rods no");
}

/* ----------------------------------------------------------------------
   bins of about the mean triangle edge, no smaller than the largest bead diameter
------------------------------------------------------------------------- */

void FixWallMesh::build_index()
{
  double r = 0.0;
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->mask[i] & groupbit) r = std::max(r, atom->radius[i]);
  MPI_Allreduce(&r, &rmax, 1, MPI_DOUBLE, MPI_MAX, world);
  if (rmax <= 0.0) error->all(FLERR, "Fix wall/mesh: the beads of group {} have no radius",
                              group->names[igroup]);
  walls.build_index(rmax);
  index_built = 1;
  if (comm->me == 0)
    utils::logmesg(lmp, "fix wall/mesh: {} triangles in {} bins of {:.4g} m\n",
                   walls.triangles().size(), walls.index().nbins(), walls.index().bin_size());
}

/* ----------------------------------------------------------------------
   refuse beads that overlap a wall or sit behind it (normals point into the fluid)
------------------------------------------------------------------------- */

void FixWallMesh::check_start()
{
  Report report(error);
  const vf::StartBad bad = pass(report).bead_start_scan(rmax);
  double tag, all[6];
  if (vf_mpi::first_bad(world, bad, 6, tag, all))
    error->all(FLERR, vf::bead_start_message(contacts, tag, all));
}

/* ----------------------------------------------------------------------
   refuse rods whose axis starts across a wall edge (closer than 0.99 of the capsule radius,
   hertz: of its hard core, at a point inside the rod); ghosts are current at setup
------------------------------------------------------------------------- */

void FixWallMesh::check_rods_start()
{
  Report report(error);
  const vf::StartBad bad = pass(report).rod_start_scan([this](int i, int m) {
    if (atom->bond_type[i][m] <= 0) return -1;
    const tagint tj = atom->bond_atom[i][m];
    if (!force->newton_bond && atom->tag[i] > tj) return -1;
    const int j = atom->map(tj);
    return j < 0 ? -1 : domain->closest_image(i, j);    // missing: reported by the first step
  });
  double tag, all[4];
  if (vf_mpi::first_bad(world, bad, 4, tag, all))
    error->all(FLERR, vf::rod_start_message(contacts, tag, all));
}

/* ---------------------------------------------------------------------- */

void FixWallMesh::setup(int /*vflag*/)
{
  if (!index_built) build_index();
  {
    Report report(error);
    pass(report).begin_run(rmax);
  }
  // moving walls: the checks and the contact forces in the wall's current pose
  const bool frame = motion.moving() && (startcheck || hertz());
  if (frame) instant_to_body(wall_time);
  if (startcheck) check_start();
  if (startcheck && rods_active) check_rods_start();
  contacts.warned_core = 0;
  if (hertz()) {
    contact_forces(1);
    if (rods_active) rod_forces(1);
  }
  if (frame) instant_to_world();
  if (hertz()) stop_on_hertz_error();
}

/* ----------------------------------------------------------------------
   swept-sphere contact over the step (seed eq. 33-40 at each impact; vf::WallPass)
------------------------------------------------------------------------- */

void FixWallMesh::post_integrate()
{
  // the wall's time: accumulated step by step (reset_timestep and a changed dt keep it)
  const double t0 = wall_time;
  wall_time += update->dt;
  if (motion.moving()) step_to_body(t0, wall_time);
  grow_rod_buffers();
  Report report(error);
  vf::WallPass p = pass(report);
  p.sweep_beads();
  if (rods_active) {
    Engine engine(this);
    const vf::LocalIndexKey key{(long long) neighbor->ncalls, (long long) atom->nbonds, atom->nlocal,
                             atom->nlocal + atom->nghost};
    p.rod_contacts(engine, rodlist, rodkey.changed(key));
  }
  if (motion.moving()) step_to_world(wall_time);
  if (hertz()) stop_on_hertz_error();
}

/* ---------------------------------------------------------------------- */

void FixWallMesh::grow_rod_buffers()
{
  if (!rods_active || atom->nmax <= nmax_rod) return;
  const int old = nmax_rod;
  nmax_rod = atom->nmax;
  memory->grow(xleg, nmax_rod, 3, "wall/mesh:xleg");
  memory->grow(legtau, nmax_rod, "wall/mesh:legtau");
  memory->grow(dbuf, nmax_rod, NDBUF, "wall/mesh:dbuf");
  memory->grow(rodmoved, nmax_rod, "wall/mesh:rodmoved");
  for (int i = old; i < nmax_rod; i++) {    // ghosts not in a rod still travel in the comm
    xleg[i][0] = xleg[i][1] = xleg[i][2] = 0.0;
    legtau[i] = rodmoved[i] = 0.0;
  }
}

/* ----------------------------------------------------------------------
   rod-wall contact (vf::WallPass::rod_contacts, docs/fix_wall_mesh.md): rods come from the
   bond topology: the rank that owns the bead storing the bond (newton_bond on; off: the bead
   of lower ID) handles it, the other bead may be a ghost. The engine's part: the partner
   lookup, forward and reverse comm and the maximum over the ranks (FixWallMesh::Engine).
------------------------------------------------------------------------- */


// the rod of bond m of owned bead i if this rank handles it: its other bead, else -1
int FixWallMesh::partner(int i, int m)
{
  const tagint *tag = atom->tag;
  if (atom->bond_type[i][m] <= 0) return -1;    // a broken bond is no rod
  const tagint tj = atom->bond_atom[i][m];
  if (!force->newton_bond && tag[i] > tj) return -1;    // stored twice: the lower ID handles it
  int j = atom->map(tj);
  if (j < 0)
    error->one(FLERR, "Fix wall/mesh: bead {} of the rod {}-{} is missing on this rank: "
                      "increase comm_modify cutoff beyond the longest rod",
               (long) tj, (long) tag[i], (long) tj);
  // without periodicity j is the only copy
  if (domain->xperiodic || domain->yperiodic || domain->zperiodic) j = domain->closest_image(i, j);
  return (atom->mask[j] & groupbit) ? j : -1;
}

/* ----------------------------------------------------------------------
   forward: end and leg start positions, velocity, spin, leg fraction of owned beads to ghosts;
   reverse: the rod pass's changes from ghosts to owners (summed)
------------------------------------------------------------------------- */

int FixWallMesh::pack_forward_comm(int n, int *list, double *buf, int pbc_flag, int *pbc)
{
  double shift[3] = {0.0, 0.0, 0.0};
  if (pbc_flag) {
    shift[0] = pbc[0] * domain->xprd;
    shift[1] = pbc[1] * domain->yprd;
    shift[2] = pbc[2] * domain->zprd;
  }
  int m = 0;
  for (int k = 0; k < n; k++) {
    const int i = list[k];
    for (int c = 0; c < 3; c++) buf[m++] = atom->x[i][c] + shift[c];
    for (int c = 0; c < 3; c++) buf[m++] = xleg[i][c] + shift[c];
    for (int c = 0; c < 3; c++) buf[m++] = atom->v[i][c];
    for (int c = 0; c < 3; c++) buf[m++] = atom->omega[i][c];
    buf[m++] = legtau[i];
    buf[m++] = rodmoved[i];
    buf[m++] = travel[i];
  }
  return m;
}

void FixWallMesh::unpack_forward_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++) {
    for (int c = 0; c < 3; c++) atom->x[i][c] = buf[m++];
    for (int c = 0; c < 3; c++) xleg[i][c] = buf[m++];
    for (int c = 0; c < 3; c++) atom->v[i][c] = buf[m++];
    for (int c = 0; c < 3; c++) atom->omega[i][c] = buf[m++];
    legtau[i] = buf[m++];
    rodmoved[i] = buf[m++];
    travel[i] = buf[m++];
  }
}

int FixWallMesh::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++)
    for (int k = 0; k < NDBUF; k++) buf[m++] = dbuf[i][k];
  return m;
}

void FixWallMesh::unpack_reverse_comm(int n, int *list, double *buf)
{
  int m = 0;
  for (int k = 0; k < n; k++) {
    const int i = list[k];
    for (int c = 0; c < NDBUF; c++) dbuf[i][c] += buf[m++];
  }
}

/* ---------------------------------------------------------------------- */

void FixWallMesh::post_force(int)
{
  if (hertz()) {
    if (motion.moving()) instant_to_body(wall_time);
    contact_forces(0);
    if (rods_active) rod_forces(0);
    if (motion.moving()) instant_to_world();
    stop_on_hertz_error();
  }
}

/* ----------------------------------------------------------------------
   hertz: stop on all ranks with the first rank's step-check message, so that the message
   reaches the screen and log whichever rank found the unresolved contact (error->one from a
   rank other than 0 can be lost when MPI aborts)
------------------------------------------------------------------------- */

void FixWallMesh::stop_on_hertz_error()
{
  std::string msg;
  msg.swap(contacts.hertz_error);    // a later run starts clean
  if (vf_mpi::first_message(world, comm->me, comm->nprocs, msg)) error->all(FLERR, msg);
}

/* ----------------------------------------------------------------------
   soft Hertz spring-dashpot on the nearest feature, same e_n as the impulse model
   (vf::WallContacts::bead_force). At a run's setup (setup = 1) no time passes: the impulse is
   not tallied, and a bead that has not moved since the last evaluation (same step, same
   position: a following run or a restart) gets the force of that evaluation again.
------------------------------------------------------------------------- */

void FixWallMesh::contact_forces(int setup)
{
  Report report(error);
  pass(report).bead_forces(setup != 0, (double) update->ntimestep);
}

/* ----------------------------------------------------------------------
   the core's view of this call (vf::WallPass): the atom arrays and per-atom rows
------------------------------------------------------------------------- */

vf::WallPass FixWallMesh::pass(vf::WallReport &report)
{
  const vf::WallAtoms a{{atom->x, atom->v, atom->omega, atom->f, atom->torque, atom->radius,
                         atom->rmass, vimpact, fcache, xleg, legtau, dbuf},
                        atom->tag, atom->mask, groupbit, atom->nlocal,
                        atom->nlocal + atom->nghost, atom->num_bond, travel, ccount, clist,
                        cdist, cref, rodclear, rodstate, rodmoved, fsave};
  return {contacts, walls, motion, frame_R, step_t0, update->dt, rods_active != 0,
          usecache != 0, report, a};
}

/* ----------------------------------------------------------------------
   hertz rod-edge contact (vf::WallContacts::rod_force): the spring-dashpot at the rod's
   nearest open or convex edge point inside the rod, force and spin torque shared (1 - u) : u
   by the two beads. All rods are evaluated from the same state (forces add), the ghost bead's
   share goes to its owner by reverse comm. Setup: as for beads, a rod whose beads have not
   moved since the last evaluation gets that force again.
------------------------------------------------------------------------- */

void FixWallMesh::rod_forces(int setup)
{
  grow_rod_buffers();
  Report report(error);
  Engine engine(this);
  pass(report).rod_forces(engine, setup != 0, (double) update->ntimestep);
}

/* ---------------------------------------------------------------------- */

void FixWallMesh::sum_tallies()
{
  MPI_Allreduce(contacts.tally.data(), contacts.sum.data(), contacts.ntally(), MPI_DOUBLE, MPI_SUM,
                world);
}

double FixWallMesh::compute_scalar()
{
  sum_tallies();
  return contacts.scalar();
}

double FixWallMesh::compute_vector(int n)
{
  // after the tallies: the walls' time (s) and travel
  if (n >= contacts.ntally()) return contacts.motion_value(n, wall_time, motion);
  sum_tallies();
  return contacts.sum[n];
}

/* ----------------------------------------------------------------------
   global restart state (vf::WallContacts::restart_values): number of walls, number of
   triangles, the summed tallies, the walls' time
------------------------------------------------------------------------- */

void FixWallMesh::write_restart(FILE *fp)
{
  sum_tallies();
  const std::vector<double> list = contacts.restart_values(walls.triangles().size(), wall_time);
  if (comm->me == 0) {
    const int size = (int) (list.size() * sizeof(double));
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list.data(), sizeof(double), list.size(), fp);
  }
}

void FixWallMesh::restart(char *buf)
{
  const vf::WallContacts::RestartHead head = contacts.restart_head(buf);
  const std::string bad = contacts.restart_walls(head, id);
  if (!bad.empty()) error->all(FLERR, bad);
  const std::string moved = contacts.restart_triangles(head, id, walls.triangles().size());
  if (!moved.empty() && comm->me == 0) error->warning(FLERR, moved);
  contacts.restart_read(buf, head, comm->me == 0, wall_time);
}

/* ---------------------------------------------------------------------- */

void FixWallMesh::grow_arrays(int nmax)
{
  memory->grow(vimpact, nmax, "wall/mesh:vimpact");
  memory->grow(fcache, nmax, NCACHE, "wall/mesh:fcache");
  memory->grow(rodstate, nmax, RSLOTS * NRS, "wall/mesh:rodstate");
  for (int i = nmax_v; i < nmax; i++) {
    vimpact[i] = 0.0;
    for (int k = 0; k < NCACHE; k++) fcache[i][k] = 0.0;
    fcache[i][CSTEP] = -1.0;
    for (int k = 0; k < RSLOTS * NRS; k++) rodstate[i][k] = 0.0;
  }
  nmax_v = std::max(nmax_v, nmax);
  vector_atom = vimpact;
  memory->grow(ccount, nmax, "wall/mesh:ccount");
  memory->grow(clist, nmax, KMAX, "wall/mesh:clist");
  memory->grow(cdist, nmax, KMAX, "wall/mesh:cdist");
  memory->grow(cref, nmax, 3, "wall/mesh:cref");
  memory->grow(travel, nmax, "wall/mesh:travel");
  for (int i = nmax_c; i < nmax; i++) travel[i] = 0.0;
  memory->grow(rodclear, nmax, RCSLOTS * NRC, "wall/mesh:rodclear");
  for (int i = nmax_c; i < nmax; i++) clear_caches(i);
  nmax_c = std::max(nmax_c, nmax);
}

void FixWallMesh::clear_caches(int i)
{
  vf::clear_bead_caches(ccount[i], rodclear[i]);
}

void FixWallMesh::copy_arrays(int i, int j, int)
{
  vimpact[j] = vimpact[i];
  for (int k = 0; k < NCACHE; k++) fcache[j][k] = fcache[i][k];
  for (int k = 0; k < RSLOTS * NRS; k++) rodstate[j][k] = rodstate[i][k];
  ccount[j] = ccount[i];
  for (int k = 0; k < std::max(ccount[i], 0); k++) {
    clist[j][k] = clist[i][k];
    cdist[j][k] = cdist[i][k];
  }
  for (int k = 0; k < 3; k++) cref[j][k] = cref[i][k];
  travel[j] = travel[i];
  for (int k = 0; k < RCSLOTS * NRC; k++) rodclear[j][k] = rodclear[i][k];
}

void FixWallMesh::set_arrays(int i)
{
  vimpact[i] = 0.0;
  for (int k = 0; k < NCACHE; k++) fcache[i][k] = 0.0;
  fcache[i][CSTEP] = -1.0;
  for (int k = 0; k < RSLOTS * NRS; k++) rodstate[i][k] = 0.0;
  clear_caches(i);
}

int FixWallMesh::pack_exchange(int i, double *buf)
{
  buf[0] = vimpact[i];
  for (int k = 0; k < NCACHE; k++) buf[1 + k] = fcache[i][k];
  for (int k = 0; k < RSLOTS * NRS; k++) buf[1 + NCACHE + k] = rodstate[i][k];
  buf[1 + NCACHE + RSLOTS * NRS] = travel[i];    // exchange only (not in restart files)
  return 2 + NCACHE + RSLOTS * NRS;
}

int FixWallMesh::unpack_exchange(int nlocal, double *buf)
{
  vimpact[nlocal] = buf[0];
  for (int k = 0; k < NCACHE; k++) fcache[nlocal][k] = buf[1 + k];
  for (int k = 0; k < RSLOTS * NRS; k++) rodstate[nlocal][k] = buf[1 + NCACHE + k];
  clear_caches(nlocal);    // the search cache is rebuilt on the new rank
  travel[nlocal] = buf[1 + NCACHE + RSLOTS * NRS];    // rods of other beads refer to it
  return 2 + NCACHE + RSLOTS * NRS;
}

/* ----------------------------------------------------------------------
   per-atom restart: buf[0] = number of values including itself, then the exchange values
------------------------------------------------------------------------- */

int FixWallMesh::pack_restart(int i, double *buf)
{
  buf[0] = 2 + NCACHE + RSLOTS * NRS;
  buf[1] = vimpact[i];    // the exchange values without travel (a rank-local search bound)
  for (int k = 0; k < NCACHE; k++) buf[2 + k] = fcache[i][k];
  for (int k = 0; k < RSLOTS * NRS; k++) buf[2 + NCACHE + k] = rodstate[i][k];
  return 2 + NCACHE + RSLOTS * NRS;
}

void FixWallMesh::unpack_restart(int nlocal, int nth)
{
  double *extra = atom->extra[nlocal];
  int m = 0;
  for (int k = 0; k < nth; k++) m += (int) extra[m];    // skip the values of earlier fixes
  clear_caches(nlocal);
  if ((int) extra[m] < 2 + NCACHE + RSLOTS * NRS) {
    // written before the rod states existed: bead values only
    vimpact[nlocal] = extra[m + 1];
    for (int k = 0; k < NCACHE; k++) fcache[nlocal][k] = extra[m + 2 + k];
    for (int k = 0; k < RSLOTS * NRS; k++) rodstate[nlocal][k] = 0.0;
    return;
  }
  vimpact[nlocal] = extra[m + 1];
  for (int k = 0; k < NCACHE; k++) fcache[nlocal][k] = extra[m + 2 + k];
  for (int k = 0; k < RSLOTS * NRS; k++) rodstate[nlocal][k] = extra[m + 2 + NCACHE + k];
  travel[nlocal] = 0.0;
}

int FixWallMesh::size_restart(int)
{
  return 2 + NCACHE + RSLOTS * NRS;
}

int FixWallMesh::maxsize_restart()
{
  return 2 + NCACHE + RSLOTS * NRS;
}

double FixWallMesh::memory_usage()
{
  return (double) atom->nmax * (1 + NCACHE + RSLOTS * NRS) * sizeof(double) +
      (double) nmax_rod * (5 + NDBUF) * sizeof(double) +
      (double) nmax_c * (sizeof(int) * (1 + KMAX) + sizeof(double) * (KMAX + 4 + RCSLOTS * NRC)) +
      (double) walls.triangles().size() * sizeof(vf::Triangle) + (double) nmax_f * NFS * sizeof(double);
}

/* ----------------------------------------------------------------------
   moving walls. The mesh and the search caches stay in the wall's body frame (its pose at
   time 0), so the grid, the per-bead triangle lists and the rod edge clearances hold as for a
   fixed wall; the beads are taken into that frame and back. The impact laws then act on the
   motion relative to the wall's surface.

   A step (post_integrate) from t0 to t1: each bead's straight world motion x - dt v -> x
   becomes the straight body-frame motion between its body positions at t0 and t1 (exact for a
   translation; for a rotation the chord of the relative path, which bends by about
   |x - o| (omega dt)^2 / 8), with the velocity of that motion; the spin is taken relative to the
   wall's and turned into the frame of the step's middle. Afterwards the position comes back
   from the pose at t1, the changes of velocity and spin (the impacts) turned back likewise.
   A translation adds and subtracts V only, so move linear 0 0 0 is a fixed wall bit for bit.
------------------------------------------------------------------------- */

void FixWallMesh::grow_frame()
{
  if (atom->nmax <= nmax_f) return;
  nmax_f = atom->nmax;
  memory->grow(fsave, nmax_f, NFS, "wall/mesh:fsave");
}

void FixWallMesh::step_to_body(double t0, double t1)
{
  grow_frame();
  if (motion.rotating()) {
    step_t0 = t0;
    motion.rotation(0.5 * (t0 + t1), frame_R);
  }
  Report report(error);
  pass(report).beads_step_to_body(t0, t1);
}

void FixWallMesh::step_to_world(double t1)
{
  Report report(error);
  pass(report).beads_step_to_world(t1);
  if (motion.rotating()) motion.rotation(0.0, frame_R);
}

/* ----------------------------------------------------------------------
   at time t (start checks, hertz forces): the positions of the group's owned and ghost beads
   in the wall's pose at t, their velocities relative to the wall's surface velocity there and
   their spins relative to the wall's, and (rotate) the owned beads' forces and torques, all in
   the body frame; instant_to_world restores the positions, velocities and spins and turns the
   forces and torques (with the contact forces added) back
------------------------------------------------------------------------- */

void FixWallMesh::instant_to_body(double t)
{
  grow_frame();
  motion.rotation(t, frame_R);
  Report report(error);
  pass(report).beads_instant_to_body(t);
}

void FixWallMesh::instant_to_world()
{
  Report report(error);
  pass(report).beads_instant_to_world();
  motion.rotation(0.0, frame_R);
}
