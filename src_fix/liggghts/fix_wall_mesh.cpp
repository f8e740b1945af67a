/* ----------------------------------------------------------------------
   vortexfiber: fix wall/mesh on LIGGGHTS 3.8.0 (docs/fix_wall_mesh.md, docs/engines.md)

   As on LAMMPS: every rank holds the whole mesh and sweeps its own beads (vf::WallSweep);
   rods are swept after the beads in two colours with the ghost beads' legs by forward comm
   and the changes back to the owners by reverse comm; model hertz adds the spring-dashpot in
   post_force. Moving walls take the beads into the wall's body frame around each pass.
   Restart files carry the tallies, the walls' time and the beads' contact states (the layout
   of the LAMMPS fix).
------------------------------------------------------------------------- */

#include "fix_wall_mesh.h"

#include "liggghts_glue.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "memory.h"
#include "modify.h"
#include "neighbor.h"
#include "update.h"

#include "vec3.h"
#include "wall_pass.h"
#include "../mpi/vf_mpi_wall.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <mpi.h>

using namespace LAMMPS_NS;
using namespace FixConst;
using vf_liggghts::num;

namespace {
enum { CALLBACK_GROW = 0, CALLBACK_RESTART = 1 };    // Atom::add_callback of LAMMPS 2013
constexpr int NFWD = 15;            // rods: x, leg start, v, omega, leg fraction, changed, travel

// the contact code's messages by LIGGGHTS's error calls
struct Report : vf::WallReport {
  LAMMPS *lmp;
  explicit Report(LAMMPS *l) : lmp(l) {}
  void warning(const std::string &msg) { lmp->error->warning(FLERR, vf_liggghts::lasting(msg)); }
  void one(const std::string &msg) { vf_liggghts::one(lmp, FLERR, msg); }
};
}    // namespace

// the rod passes' engine side (vf::WallEngine): comm, the maximum over the ranks, partners
class FixWallMesh::Engine final : public vf::WallEngine {
 public:
  explicit Engine(FixWallMesh *f) : fix(f) {}
  void forward() { fix->comm->forward_comm_fix(fix); }
  void reverse() { fix->comm->reverse_comm_fix(fix); }
  int max_all(int n) { return vf_mpi::max_all(fix->world, fix->comm->nprocs, n); }
  int partner(int i, int m) { return fix->partner(i, m); }

 private:
  FixWallMesh *fix;
};

/* ---------------------------------------------------------------------- */

FixWallMesh::FixWallMesh(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), startcheck(1), usecache(1), rods(1), rods_active(0), scale(1.0),
    rmax(0.0), index_built(0), keep_rows(0), nmax(0), vimpact(NULL),
    fcache(NULL), ccount(NULL), clist(NULL), cdist(NULL), cref(NULL), travel(NULL), fsave(NULL),
    nmax_rod(0), xleg(NULL), legtau(NULL), dbuf(NULL), rodmoved(NULL), rodstate(NULL),
    rodclear(NULL), wall_time(0.0), step_t0(0.0)
{
  auto fail = [&](const std::string &m) { vf_liggghts::all(lmp, FLERR, m); };
  if (narg < 4) fail("Illegal fix wall/mesh command: missing argument(s)");
  int iarg = 3;
  std::vector<std::string> &files = contacts.files;
  vf::ImpactMaterial &mat = contacts.mat;
  double &core = contacts.core;
  while (iarg < narg && vf::is_stl_name(arg[iarg])) files.emplace_back(arg[iarg++]);
  if (files.empty())
    fail(std::string("Fix wall/mesh needs at least one STL file (*.stl), got ") + arg[3]);

  auto number = [&](int k) { return vf_liggghts::numeric(lmp, FLERR, arg[k]); };
  auto positive = [&](const std::string &what, int k) {
    const double x = number(k);
    if (!(x > 0.0)) fail("Fix wall/mesh " + what + " must be > 0, got " + arg[k]);
    return x;
  };
  auto poisson = [&](const std::string &what, int k) {
    const double x = number(k);
    if (x <= -1.0 || x > 0.5)
      fail("Fix wall/mesh " + what + " Poisson's ratio must be in (-1, 0.5], got " + arg[k]);
    return x;
  };
  auto logical = [&](const std::string &key, int k) {
    const std::string v = arg[k];
    if (v == "yes" || v == "on" || v == "true") return 1;
    if (v == "no" || v == "off" || v == "false") return 0;
    fail("Fix wall/mesh " + key + " must be yes or no, got " + v);
    return 0;
  };

  std::string move;
  double mv[7] = {0, 0, 0, 0, 0, 0, 0};
  while (iarg < narg) {
    const std::string key = arg[iarg];
    auto need = [&](int n) {
      if (iarg + n >= narg) fail("Illegal fix wall/mesh " + key + " command: missing argument(s)");
    };
    if (key == "units") {
      need(1);
      const std::string u = arg[iarg + 1];
      if (u == "m") scale = 1.0;
      else if (u == "mm") scale = 1e-3;
      else if (u == "um") scale = 1e-6;
      else fail("Fix wall/mesh units must be m, mm or um, got " + u);
      iarg += 2;
    } else if (key == "model") {
      need(1);
      const vf::WallModel *m = vf::wall_models().find(arg[iarg + 1]);
      if (!m) fail("Fix wall/mesh: " + vf::wall_models().unknown(arg[iarg + 1]));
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
      mat.friction = number(iarg + 1);
      if (mat.friction < 0.0)
        fail(std::string("Fix wall/mesh friction must be >= 0, got ") + arg[iarg + 1]);
      iarg += 2;
    } else if (key == "vy") {
      need(1);
      const std::string m = arg[iarg + 1];
      if (m == "sphere") contacts.vy_mass = false;
      else if (m == "mass") contacts.vy_mass = true;
      else fail("Fix wall/mesh vy must be sphere or mass, got " + m);
      iarg += 2;
    } else if (key == "core") {
      need(1);
      core = number(iarg + 1);
      if (core <= 0.0 || core >= 1.0)
        fail(std::string("Fix wall/mesh core must be in (0, 1), got ") + arg[iarg + 1]);
      iarg += 2;
    } else if (key == "rods" || key == "cache" || key == "check") {
      need(1);
      const int on = logical(key, iarg + 1);
      if (key == "rods") rods = on;
      else if (key == "cache") usecache = on;
      else startcheck = on;
      iarg += 2;
    } else if (key == "move") {
      need(1);
      if (!move.empty()) fail("Fix wall/mesh keyword move is given twice");
      move = arg[iarg + 1];
      if (move == "linear") {
        if (iarg + 4 >= narg) fail("Illegal fix wall/mesh move linear command: missing argument(s)");
        for (int k = 0; k < 3; k++) mv[k] = number(iarg + 2 + k);
        iarg += 5;
      } else if (move == "rotate") {
        if (iarg + 9 >= narg) fail("Illegal fix wall/mesh move rotate command: missing argument(s)");
        for (int k = 0; k < 6; k++) mv[k] = number(iarg + 2 + k);
        if (strcmp(arg[iarg + 8], "period") != 0)
          fail(std::string("Fix wall/mesh move rotate needs 'period T' after the origin and the "
                           "axis, got ") + arg[iarg + 8]);
        mv[6] = number(iarg + 9);
        iarg += 10;
      } else {
        fail("Fix wall/mesh move must be linear or rotate, got " + move);
      }
    } else {
      fail("Unknown fix wall/mesh keyword " + key);
    }
  }

  try {
    if (move == "linear") {
      const double v[3] = {mv[0] * scale, mv[1] * scale, mv[2] * scale};
      motion = vf::WallMotion::linear(v);
    } else if (move == "rotate") {
      const double o[3] = {mv[0] * scale, mv[1] * scale, mv[2] * scale};
      motion = vf::WallMotion::rotate(o, &mv[3], mv[6]);
    }
  } catch (std::exception &e) {
    fail(std::string("Fix wall/mesh ") + e.what());
  }
  motion.rotation(0.0, frame_R);

  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    fail("Fix wall/mesh needs per-atom radius, rmass, omega and torque: on LIGGGHTS use "
         "atom_style sphere or hybrid molecular sphere");
  if (atom->map_style == 0) fail("Fix wall/mesh needs an atom map: atom_modify map array");

  std::vector<vf::Triangle> tri;
  for (size_t w = 0; w < files.size(); w++) {
    try {
      auto t = vf::read_stl(files[w], scale, (int) w);
      const int nopen = vf::check_mesh(t, files[w]);
      vf_liggghts::log(lmp, "fix wall/mesh: " + num((long long) t.size()) + " triangles from " +
                                files[w] + " (" + num(nopen) + " open edges)\n");
      tri.insert(tri.end(), t.begin(), t.end());
    } catch (std::exception &e) {
      fail(std::string("Fix wall/mesh: ") + e.what());
    }
  }
  walls.set_mesh(std::move(tri));
  walls.rfac = hertz() ? core : 1.0;
  walls.friction = mat.friction;
  walls.usecache = usecache != 0;

  contacts.init();
  scalar_flag = 1;
  vector_flag = 1;
  size_vector = 4 * (int) files.size() + 3;
  global_freq = 1;
  extscalar = 1;
  extvector = -1;
  extlist = new int[size_vector];
  for (int k = 0; k < size_vector; k++) extlist[k] = k < size_vector - 2 ? 1 : 0;
  peratom_flag = 1;
  size_peratom_cols = 0;
  peratom_freq = 1;
  create_attribute = 1;
  restart_global = 1;
  restart_peratom = 1;
  comm_forward = NFWD;
  comm_reverse = NDBUF;

  grow_arrays(atom->nmax);
  atom->add_callback(CALLBACK_GROW);
  atom->add_callback(CALLBACK_RESTART);
}

FixWallMesh::~FixWallMesh()
{
  if (modify->find_fix(id) >= 0) {
    atom->delete_callback(id, CALLBACK_GROW);
    atom->delete_callback(id, CALLBACK_RESTART);
  }
  memory->destroy(vimpact);
  memory->destroy(fcache);
  memory->destroy(ccount);
  memory->destroy(clist);
  memory->destroy(cdist);
  memory->destroy(cref);
  memory->destroy(travel);
  memory->destroy(fsave);
  memory->destroy(rodstate);
  memory->destroy(rodclear);
  memory->destroy(xleg);
  memory->destroy(legtau);
  memory->destroy(dbuf);
  memory->destroy(rodmoved);
  delete[] extlist;
  extlist = NULL;
}

int FixWallMesh::setmask()
{
  int mask = POST_INTEGRATE;
  if (hertz()) mask |= POST_FORCE;
  return mask;
}

void FixWallMesh::init()
{
  if (strstr(update->integrate_style, "respa"))
    vf_liggghts::all(lmp, FLERR, "Fix wall/mesh does not support run_style respa");
  rods_active = rods && atom->molecular && atom->num_bond && atom->bond_atom;
  if (rods_active && domain->triclinic)
    vf_liggghts::all(lmp, FLERR, "Fix wall/mesh rod contact does not support triclinic boxes: use "
                                 "rods no");
  if (rods_active && motion.rotating() &&
      (domain->xperiodic || domain->yperiodic || domain->zperiodic))
    vf_liggghts::all(lmp, FLERR, "Fix wall/mesh move rotate with rod contact does not support "
                                 "periodic boxes: use boundary f or s, or rods no");
}

void FixWallMesh::build_index()
{
  double r = 0.0;
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->mask[i] & groupbit) r = std::max(r, atom->radius[i]);
  MPI_Allreduce(&r, &rmax, 1, MPI_DOUBLE, MPI_MAX, world);
  if (rmax <= 0.0)
    vf_liggghts::all(lmp, FLERR, std::string("Fix wall/mesh: the beads of group ") +
                                     group->names[igroup] + " have no radius");
  walls.build_index(rmax);
  index_built = 1;
  vf_liggghts::log(lmp, "fix wall/mesh: " + num((long long) walls.triangles().size()) +
                            " triangles in " + num((long long) walls.index().nbins()) +
                            " bins of " + num(walls.index().bin_size(), 4) + " m\n");
}

/* ----------------------------------------------------------------------
   refuse beads that overlap a wall or sit behind it, rods that start across an edge; the
   bead (rod) of lowest ID is reported on every rank
------------------------------------------------------------------------- */

void FixWallMesh::check_start()
{
  Report report(lmp);
  const vf::StartBad bad = pass(report).bead_start_scan(rmax);
  double tag, all[6];
  if (vf_mpi::first_bad(world, bad, 6, tag, all))
    vf_liggghts::all(lmp, FLERR, vf::bead_start_message(contacts, tag, all));
}

void FixWallMesh::check_rods_start()
{
  Report report(lmp);
  const vf::StartBad bad = pass(report).rod_start_scan([this](int i, int m) {
    if (atom->bond_type[i][m] <= 0) return -1;
    const int tj = atom->bond_atom[i][m];
    if (!force->newton_bond && atom->tag[i] > tj) return -1;
    const int j = atom->map(tj);
    return j < 0 ? -1 : domain->closest_image(i, j);    // missing: reported by the first step
  });
  double tag, all[4];
  if (vf_mpi::first_bad(world, bad, 4, tag, all))
    vf_liggghts::all(lmp, FLERR, vf::rod_start_message(contacts, tag, all));
}

/* ---------------------------------------------------------------------- */

void FixWallMesh::setup(int /*vflag*/)
{
  keep_rows = 0;
  if (!index_built) build_index();
  {
    Report report(lmp);
    pass(report).begin_run(rmax);
  }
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

// the sweeps of the step (vf::WallPass), then the rods'
void FixWallMesh::post_integrate()
{
  const double t0 = wall_time;
  wall_time += update->dt;
  if (motion.moving()) step_to_body(t0, wall_time);
  grow_rod_buffers();
  Report report(lmp);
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

vf::WallPass FixWallMesh::pass(vf::WallReport &report)
{
  const vf::WallAtoms a = {{atom->x, atom->v, atom->omega, atom->f, atom->torque, atom->radius,
                            atom->rmass, vimpact, fcache, xleg, legtau, dbuf},
                           atom->tag, atom->mask, groupbit, atom->nlocal,
                           atom->nlocal + atom->nghost, atom->num_bond, travel, ccount, clist,
                           cdist, cref, rodclear, rodstate, rodmoved, fsave};
  return {contacts, walls, motion, frame_R, step_t0, update->dt, rods_active != 0,
          usecache != 0, report, a};
}

/* ----------------------------------------------------------------------
   rods: as on LAMMPS (docs/fix_wall_mesh.md): the owner of the bead that stores the bond
   handles the rod, in two colours (the parity of the lower bead ID), the changes of a colour's
   rods summed on the beads' owners (reverse comm) before the next colour; twice
------------------------------------------------------------------------- */

void FixWallMesh::grow_rod_buffers()
{
  if (!rods_active || atom->nmax <= nmax_rod) return;
  const int old = nmax_rod;
  nmax_rod = atom->nmax;
  memory->grow(xleg, nmax_rod, 3, "wall/mesh:xleg");
  memory->grow(legtau, nmax_rod, "wall/mesh:legtau");
  memory->grow(dbuf, nmax_rod, NDBUF, "wall/mesh:dbuf");
  memory->grow(rodmoved, nmax_rod, "wall/mesh:rodmoved");
  for (int i = old; i < nmax_rod; i++) {
    xleg[i][0] = xleg[i][1] = xleg[i][2] = 0.0;
    legtau[i] = rodmoved[i] = 0.0;
  }
}

// the rod of bond m of owned bead i if this rank handles it: its other bead, else -1
int FixWallMesh::partner(int i, int m)
{
  if (atom->bond_type[i][m] <= 0) return -1;
  const int tj = atom->bond_atom[i][m];
  if (!force->newton_bond && atom->tag[i] > tj) return -1;
  int j = atom->map(tj);
  if (j < 0)
    vf_liggghts::one(lmp, FLERR, "Fix wall/mesh: bead " + num(tj) + " of the rod " +
                     num(atom->tag[i]) + "-" + num(tj) + " is missing on this rank: increase "
                     "communicate single cutoff beyond the longest rod");
  j = domain->closest_image(i, j);
  return (atom->mask[j] & groupbit) ? j : -1;
}

int FixWallMesh::pack_comm(int n, int *list, double *buf, int pbc_flag, int *pbc)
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
  return NFWD;    // LAMMPS 2013: values per atom
}

void FixWallMesh::unpack_comm(int n, int first, double *buf)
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
  return NDBUF;    // LAMMPS 2013: values per atom
}

void FixWallMesh::unpack_reverse_comm(int n, int *list, double *buf)
{
  int m = 0;
  for (int k = 0; k < n; k++)
    for (int c = 0; c < NDBUF; c++) dbuf[list[k]][c] += buf[m++];
}

/* ---------------------------------------------------------------------- */

void FixWallMesh::post_force(int /*vflag*/)
{
  if (!hertz()) return;
  if (motion.moving()) instant_to_body(wall_time);
  contact_forces(0);
  if (rods_active) rod_forces(0);
  if (motion.moving()) instant_to_world();
  stop_on_hertz_error();
}

// the first rank's unresolved-contact message stops every rank
void FixWallMesh::stop_on_hertz_error()
{
  std::string msg;
  msg.swap(contacts.hertz_error);
  if (vf_mpi::first_message(world, comm->me, comm->nprocs, msg)) vf_liggghts::all(lmp, FLERR, msg);
}

/* ----------------------------------------------------------------------
   hertz: the spring-dashpot on the nearest feature (vf::WallContacts::bead_force); at setup a
   bead that has not moved since the last evaluation gets that force again (as on LAMMPS)
------------------------------------------------------------------------- */

void FixWallMesh::contact_forces(int setup)
{
  Report report(lmp);
  pass(report).bead_forces(setup != 0, (double) update->ntimestep);
}

// hertz rod-edge contacts (vf::WallContacts::rod_force), the ghosts' shares by reverse comm
void FixWallMesh::rod_forces(int setup)
{
  grow_rod_buffers();
  Report report(lmp);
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
  if (n >= contacts.ntally()) return contacts.motion_value(n, wall_time, motion);
  sum_tallies();
  return contacts.sum[n];
}

/* ----------------------------------------------------------------------
   restart files: as on LAMMPS, the number of walls and of triangles, the summed tallies and the
   walls' time; per bead its hertz contact (impact speed, last force) and its rods' contacts
------------------------------------------------------------------------- */

void FixWallMesh::write_restart(FILE *fp)
{
  sum_tallies();
  std::vector<double> list = contacts.restart_values(walls.triangles().size(), wall_time);
  if (comm->me != 0) return;
  const int size = (int) (list.size() * sizeof(double));
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(&list[0], sizeof(double), list.size(), fp);
}

void FixWallMesh::restart(char *buf)
{
  const vf::WallContacts::RestartHead h = contacts.restart_head(buf);
  if (!h.rodcount || !h.timed)
    vf_liggghts::all(lmp, FLERR, std::string("Fix wall/mesh ") + id + ": the restart file holds "
                     "the fix's state in an older layout");
  const std::string walls_differ = contacts.restart_walls(h, id);
  if (!walls_differ.empty()) vf_liggghts::all(lmp, FLERR, walls_differ);
  const std::string other_mesh = contacts.restart_triangles(h, id, walls.triangles().size());
  if (comm->me == 0 && !other_mesh.empty())
    error->warning(FLERR, vf_liggghts::lasting(other_mesh));
  contacts.restart_read(buf, h, comm->me == 0, wall_time);
}

int FixWallMesh::pack_restart(int i, double *buf)
{
  buf[0] = size_restart(0);
  buf[1] = vimpact[i];
  for (int k = 0; k < NCACHE; k++) buf[2 + k] = fcache[i][k];
  for (int k = 0; k < RSLOTS * NRS; k++) buf[2 + NCACHE + k] = rodstate[i][k];
  return size_restart(0);
}

void FixWallMesh::unpack_restart(int nlocal, int nth)
{
  double *extra = atom->extra[nlocal];
  int m = 0;
  for (int k = 0; k < nth; k++) m += (int) extra[m];    // skip the values of earlier fixes
  if ((int) extra[m] != size_restart(0))
    vf_liggghts::one(lmp, FLERR, std::string("Fix wall/mesh ") + id + ": the restart file holds " +
                     num((int) extra[m] - 1) + " values per bead, this fix needs " +
                     num(size_restart(0) - 1));
  vimpact[nlocal] = extra[m + 1];
  for (int k = 0; k < NCACHE; k++) fcache[nlocal][k] = extra[m + 2 + k];
  for (int k = 0; k < RSLOTS * NRS; k++) rodstate[nlocal][k] = extra[m + 2 + NCACHE + k];
  travel[nlocal] = 0.0;
  clear_caches(nlocal);
}

int FixWallMesh::size_restart(int /*nlocal*/)
{
  return 2 + NCACHE + RSLOTS * NRS;
}

int FixWallMesh::maxsize_restart()
{
  return 2 + NCACHE + RSLOTS * NRS;
}

/* ---------------------------------------------------------------------- */

void FixWallMesh::grow_arrays(int n)
{
  memory->grow(vimpact, n, "wall/mesh:vimpact");
  memory->grow(fcache, n, NCACHE, "wall/mesh:fcache");
  memory->grow(rodstate, n, RSLOTS * NRS, "wall/mesh:rodstate");
  memory->grow(ccount, n, "wall/mesh:ccount");
  memory->grow(clist, n, KMAX, "wall/mesh:clist");
  memory->grow(cdist, n, KMAX, "wall/mesh:cdist");
  memory->grow(cref, n, 3, "wall/mesh:cref");
  memory->grow(travel, n, "wall/mesh:travel");
  memory->grow(rodclear, n, RCSLOTS * NRC, "wall/mesh:rodclear");
  memory->grow(fsave, n, vf::FRAME_ROW, "wall/mesh:fsave");
  for (int i = nmax; i < n; i++) {
    vimpact[i] = 0.0;
    for (int k = 0; k < NCACHE; k++) fcache[i][k] = 0.0;
    fcache[i][CSTEP] = -1.0;
    for (int k = 0; k < RSLOTS * NRS; k++) rodstate[i][k] = 0.0;
    travel[i] = 0.0;
    clear_caches(i);
  }
  nmax = std::max(nmax, n);
  vector_atom = vimpact;
}

void FixWallMesh::clear_caches(int i)
{
  vf::clear_bead_caches(ccount[i], rodclear[i]);
}

void FixWallMesh::copy_arrays(int i, int j, int /*delflag*/)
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

// LIGGGHTS calls set_arrays for the group's atoms at the first setup after the fix was
// defined (after pre_set_arrays): they keep their state (none, or that of a restart file);
// atoms created later start with no contact
void FixWallMesh::pre_set_arrays()
{
  keep_rows = 1;
}

void FixWallMesh::set_arrays(int i)
{
  if (keep_rows) return;
  vimpact[i] = 0.0;
  for (int k = 0; k < NCACHE; k++) fcache[i][k] = 0.0;
  fcache[i][CSTEP] = -1.0;
  for (int k = 0; k < RSLOTS * NRS; k++) rodstate[i][k] = 0.0;
  travel[i] = 0.0;
  clear_caches(i);
}

int FixWallMesh::pack_exchange(int i, double *buf)
{
  buf[0] = vimpact[i];
  for (int k = 0; k < NCACHE; k++) buf[1 + k] = fcache[i][k];
  for (int k = 0; k < RSLOTS * NRS; k++) buf[1 + NCACHE + k] = rodstate[i][k];
  buf[1 + NCACHE + RSLOTS * NRS] = travel[i];
  return 2 + NCACHE + RSLOTS * NRS;
}

int FixWallMesh::unpack_exchange(int nlocal, double *buf)
{
  vimpact[nlocal] = buf[0];
  for (int k = 0; k < NCACHE; k++) fcache[nlocal][k] = buf[1 + k];
  for (int k = 0; k < RSLOTS * NRS; k++) rodstate[nlocal][k] = buf[1 + NCACHE + k];
  clear_caches(nlocal);    // the search cache is rebuilt on the new rank
  travel[nlocal] = buf[1 + NCACHE + RSLOTS * NRS];
  return 2 + NCACHE + RSLOTS * NRS;
}

double FixWallMesh::memory_usage()
{
  return (double) nmax * ((1 + NCACHE + RSLOTS * NRS + KMAX + 4 + RCSLOTS * NRC + vf::FRAME_ROW) *
                              sizeof(double) + (1 + KMAX) * sizeof(int)) +
      (double) nmax_rod * (5 + NDBUF) * sizeof(double) +
      (double) walls.triangles().size() * sizeof(vf::Triangle);
}

/* ----------------------------------------------------------------------
   moving walls: the group's beads into the wall's body frame for a step (owned beads) or an
   instant (owned and ghost beads), and back (vf::step_to_body, vf::instant_to_body)
------------------------------------------------------------------------- */

void FixWallMesh::step_to_body(double t0, double t1)
{
  if (motion.rotating()) {
    step_t0 = t0;
    motion.rotation(0.5 * (t0 + t1), frame_R);
  }
  Report report(lmp);
  pass(report).beads_step_to_body(t0, t1);
}

void FixWallMesh::step_to_world(double t1)
{
  Report report(lmp);
  pass(report).beads_step_to_world(t1);
  if (motion.rotating()) motion.rotation(0.0, frame_R);
}

void FixWallMesh::instant_to_body(double t)
{
  motion.rotation(t, frame_R);
  Report report(lmp);
  pass(report).beads_instant_to_body(t);
}

void FixWallMesh::instant_to_world()
{
  Report report(lmp);
  pass(report).beads_instant_to_world();
  motion.rotation(0.0, frame_R);
}
