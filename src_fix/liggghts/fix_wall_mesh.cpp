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
#include "update.h"

#include "vec3.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <mpi.h>

using namespace LAMMPS_NS;
using namespace FixConst;
using vf_liggghts::num;

namespace {
enum { CALLBACK_GROW = 0, CALLBACK_RESTART = 1 };    // Atom::add_callback of LAMMPS 2013
constexpr int NGLOBAL = 2;    // restart_global header: number of walls, number of triangles
constexpr int NFWD = 15;            // rods: x, leg start, v, omega, leg fraction, changed, travel

bool is_stl(const std::string &s)
{
  if (s.size() < 4) return false;
  std::string e = s.substr(s.size() - 4);
  for (auto &c : e) c = (char) std::tolower((unsigned char) c);
  return e == ".stl";
}
}    // namespace

/* ---------------------------------------------------------------------- */

FixWallMesh::FixWallMesh(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), model(vf::WallContact::IMPULSE), vymode(VY_SPHERE), startcheck(1),
    usecache(1), rods(1), rods_active(0), scale(1.0), core(0.5), estar(0.0), vy_sphere(0.0),
    rmax(0.0), index_built(0), warned_core(0), keep_rows(0), nmax(0), vimpact(NULL),
    fcache(NULL), ccount(NULL), clist(NULL), cdist(NULL), cref(NULL), travel(NULL), fsave(NULL),
    nmax_rod(0), xleg(NULL), legtau(NULL), dbuf(NULL), rodmoved(NULL), rodstate(NULL),
    rodclear(NULL), wall_time(0.0), step_t0(0.0)
{
  auto fail = [&](const std::string &m) { vf_liggghts::all(lmp, FLERR, m); };
  if (narg < 4) fail("Illegal fix wall/mesh command: missing argument(s)");
  int iarg = 3;
  while (iarg < narg && is_stl(arg[iarg])) files.emplace_back(arg[iarg++]);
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
      model = m->contact;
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
      if (m == "sphere") vymode = VY_SPHERE;
      else if (m == "mass") vymode = VY_MASS;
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

  estar = vf::equivalent_modulus(mat);
  vy_sphere = vf::yield_velocity_sphere(mat.yield, estar, mat.rho);
  if (hertz()) damping.reset(new vf::HertzDamping());

  tally.assign(4 * files.size() + 1, 0.0);
  tally_all.assign(4 * files.size() + 1, 0.0);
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

double FixWallMesh::yield_velocity(int i) const
{
  if (vymode == VY_SPHERE) return vy_sphere;
  return vf::yield_velocity_mass(mat.yield, estar, atom->radius[i], atom->rmass[i]);
}

/* ----------------------------------------------------------------------
   refuse beads that overlap a wall or sit behind it, rods that start across an edge; the
   bead (rod) of lowest ID is reported on every rank
------------------------------------------------------------------------- */

void FixWallMesh::check_start()
{
  double **x = atom->x;
  double bad = 1e300, info[6] = {0, 0, 0, 0, 0, 0};    // x y z distance radius kind
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    if (vimpact[i] > 0.0) continue;    // in a hertz contact (a later run)
    const double R = atom->radius[i];
    double d;
    int k;
    const int kind = walls.start_state(x[i], R, rmax, d, k);
    if (kind && (double) atom->tag[i] < bad) {
      bad = (double) atom->tag[i];
      info[0] = x[i][0]; info[1] = x[i][1]; info[2] = x[i][2];
      info[3] = d; info[4] = R; info[5] = kind + 10.0 * walls.triangles()[k].wall;
    }
  }
  double badall;
  MPI_Allreduce(&bad, &badall, 1, MPI_DOUBLE, MPI_MIN, world);
  if (badall == 1e300) return;
  double mine[6] = {0, 0, 0, 0, 0, 0}, all[6];
  if (bad == badall) std::copy(info, info + 6, mine);
  MPI_Allreduce(mine, all, 6, MPI_DOUBLE, MPI_SUM, world);
  const int kind = (int) std::lround(all[5]) % 10, wall = (int) std::lround(all[5]) / 10;
  const std::string head = "Fix wall/mesh: bead " + num((long long) badall) + " at (" +
      num(all[0]) + ", " + num(all[1]) + ", " + num(all[2]) + ") starts inside wall " +
      files[wall] + ": ";
  if (kind == 1)
    vf_liggghts::all(lmp, FLERR, head + "it overlaps a triangle (distance " + num(all[3]) +
                                     " < radius " + num(all[4]) + ")");
  vf_liggghts::all(lmp, FLERR, head + "it is behind the triangles (their normals point into the "
                                   "fluid); use 'check no' to allow");
}

void FixWallMesh::check_rods_start()
{
  double **x = atom->x;
  double bad = 1e300, info[4] = {0, 0, 0, 0};    // other bead, distance, radius, wall
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    for (int m = 0; m < atom->num_bond[i]; m++) {
      if (atom->bond_type[i][m] <= 0) continue;
      const int tj = atom->bond_atom[i][m];
      if (!force->newton_bond && atom->tag[i] > tj) continue;
      int j = atom->map(tj);
      if (j < 0) continue;    // reported by the first step
      j = domain->closest_image(i, j);
      if (!(atom->mask[j] & groupbit)) continue;
      const double R = std::min(atom->radius[i], atom->radius[j]) * (hertz() ? core : 1.0);
      double d;
      int t;
      if (walls.rod_starts_across(x[i], x[j], R, d, t) && (double) atom->tag[i] < bad) {
        bad = (double) atom->tag[i];
        info[0] = (double) tj; info[1] = d; info[2] = R; info[3] = walls.triangles()[t].wall;
      }
    }
  }
  double badall;
  MPI_Allreduce(&bad, &badall, 1, MPI_DOUBLE, MPI_MIN, world);
  if (badall == 1e300) return;
  double mine[4] = {0, 0, 0, 0}, all[4];
  if (bad == badall) std::copy(info, info + 4, mine);
  MPI_Allreduce(mine, all, 4, MPI_DOUBLE, MPI_SUM, world);
  vf_liggghts::all(lmp, FLERR, "Fix wall/mesh: the rod from bead " + num((long long) badall) +
                   " to bead " + num((long long) std::lround(all[0])) + " starts across an edge "
                   "of wall " + files[(int) std::lround(all[3])] + ": its axis passes " +
                   num(all[1]) + " m from it, inside the rod's radius " + num(all[2]) +
                   " m; use 'check no' to allow");
}

/* ---------------------------------------------------------------------- */

void FixWallMesh::setup(int /*vflag*/)
{
  keep_rows = 0;
  if (!index_built) build_index();
  walls.skin = 2.0 * rmax;
  for (int i = 0; i < atom->nlocal; i++) clear_caches(i);
  const bool frame = motion.moving() && (startcheck || hertz());
  if (frame) instant_to_body(wall_time);
  if (startcheck) check_start();
  if (startcheck && rods_active) check_rods_start();
  warned_core = 0;
  if (hertz()) {
    contact_forces(1);
    if (rods_active) rod_forces(1);
  }
  if (frame) instant_to_world();
  if (hertz()) stop_on_hertz_error();
}

void FixWallMesh::post_integrate()
{
  double **x = atom->x, **v = atom->v;
  const int nlocal = atom->nlocal;
  const double dt = update->dt;
  const double t0 = wall_time;
  wall_time += dt;
  if (motion.moving()) step_to_body(t0, wall_time);
  grow_rod_buffers();
  if (rods_active)
    for (int i = 0; i < nlocal; i++) rodmoved[i] = 0.0;
  for (int i = 0; i < nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    double p0[3], d[3];
    vf::scale3(dt, v[i], d);
    vf::sub3(x[i], d, p0);    // start of the step: nve/sphere moved the bead by dt v
    if (walls.step_is_free(bead_cache(i), p0, x[i], d, atom->radius[i])) {
      vf::add3(p0, d, x[i]);
      travel[i] += std::sqrt(vf::dot3(d, d));
      if (rods_active) {
        vf::copy3(p0, xleg[i]);
        legtau[i] = 1.0;
      }
      continue;
    }
    sweep_bead(i, p0, 1.0);
  }
  if (rods_active) rod_contacts();
  if (motion.moving()) step_to_world(wall_time);
  if (hertz()) stop_on_hertz_error();
}

void FixWallMesh::sweep_bead(int i, double p0[3], double tau)
{
  struct Hooks : vf::ImpactHooks {
    FixWallMesh &fix;
    int i;
    Hooks(FixWallMesh &f, int bead) : fix(f), i(bead) {}
    void touch(int t, double vn)
    {
      const int wall = fix.walls.triangles()[t].wall;
      if (fix.hertz() && fix.vimpact[i] > 0.0) {
        if (!fix.warned_core) {
          const std::string msg = "Fix wall/mesh: bead " + num(fix.atom->tag[i]) +
              " hit the hard core (radius " + num(fix.core) + " R) of wall " + fix.files[wall] +
              " at " + num(vn, 4) + " m/s while in a Hertz contact (impact speed " +
              num(fix.vimpact[i], 4) + " m/s): its overlap passed the soft shell (too fast an "
              "impact, or a corner, where only the nearest wall acts); the rebound is below e_n";
          fix.error->warning(FLERR, vf_liggghts::lasting(msg));
        }
        fix.warned_core = 1;
        return;
      }
      if (fix.hertz())
        fix.hertz_contact_start(i, std::max(vn, 1e-30), wall, " (its hard core, within one step)");
      fix.tally[4 * wall] += 1.0;
    }
    void impulse(int t, const double J[3], const double (*R)[3])
    {
      fix.tally_impulse(fix.walls.triangles()[t].wall, J, R);
    }
  } hooks(*this, i);
  vf::SweepBead b = {atom->x[i], atom->v[i], atom->omega[i], atom->radius[i], atom->rmass[i],
                     &travel[i], yield_velocity(i), motion.rotating() ? fsave[i] : NULL};
  vf::WallStep turn;
  if (motion.rotating()) {
    turn.motion = &motion;
    turn.t0 = step_t0;
    for (int r = 0; r < 3; r++)
      for (int c = 0; c < 3; c++) turn.R[r][c] = frame_R[r][c];
  }
  vf::BeadCache bc = bead_cache(i);
  tau = walls.sweep(b, bc, p0, tau, update->dt, motion.rotating() ? &turn : NULL, hooks);
  if (rods_active) {
    vf::copy3(p0, xleg[i]);
    legtau[i] = tau;
  }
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

bool FixWallMesh::rod_far(int i, int m, int j, double R)
{
  if (!usecache || m >= RCSLOTS) return false;
  return walls.rod_far(&rodclear[i][m * NRC], xleg[i], atom->x[i], xleg[j], atom->x[j], travel[i],
                       travel[j], (double) atom->tag[j], R);
}

void FixWallMesh::rod_contacts()
{
  const int nlocal = atom->nlocal;
  comm->forward_comm_fix(this);
  rodlist.clear();
  int near = 0;
  for (int i = 0; i < nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    for (int m = 0; m < atom->num_bond[i]; m++) {
      const int j = partner(i, m);
      if (j < 0) continue;
      const double R = std::min(atom->radius[i], atom->radius[j]) * (hertz() ? core : 1.0);
      const int isnear = rod_far(i, m, j, R) ? 0 : 1;
      near |= isnear;
      rodlist.push_back({{i, j, m, std::min(atom->tag[i], atom->bond_atom[i][m]) % 2, isnear}});
    }
  }
  int anynear = near;
  if (comm->nprocs > 1) MPI_Allreduce(&near, &anynear, 1, MPI_INT, MPI_MAX, world);
  if (!anynear) return;

  int nmoved = 0;
  for (int pass = 0; pass < 4; pass++) {
    const int colour = pass % 2;
    if (pass == 2) {
      int any = nmoved;
      if (comm->nprocs > 1) MPI_Allreduce(&nmoved, &any, 1, MPI_INT, MPI_MAX, world);
      if (any == 0) break;
    }
    if (pass > 0) comm->forward_comm_fix(this);
    const int nall = nlocal + atom->nghost;
    if (nall > 0) memset(&dbuf[0][0], 0, sizeof(double) * NDBUF * nall);
    for (const auto &rod : rodlist) {
      if (rod[3] != colour) continue;
      const int i = rod[0], j = rod[1];
      const bool moved = rodmoved[i] != 0.0 || rodmoved[j] != 0.0;
      if (pass >= 2 && !moved) continue;
      if (!moved && !rod[4]) continue;
      rod_one(i, j, rod[2]);
    }
    comm->reverse_comm_fix(this);
    for (int i = 0; i < nlocal; i++) {
      double *db = dbuf[i];
      if (db[DCOUNT] == 0.0) continue;
      nmoved++;
      rodmoved[i] = 1.0;
      for (int k = 0; k < 3; k++) {
        atom->v[i][k] += db[DVX + k];
        atom->omega[i][k] += db[DWX + k];
      }
      double p0[3];
      double tau = db[DTAU];
      if (db[DCOUNT] == 1.0) {
        for (int k = 0; k < 3; k++) p0[k] = xleg[i][k] + db[DPX + k];
      } else {
        vf::copy3(xleg[i], p0);    // two rods of one colour touched this bead: it stays
        tau = 0.0;
      }
      sweep_bead(i, p0, tau);
    }
  }
}

int FixWallMesh::rod_one(int i, int j, int m)
{
  double **x = atom->x, **v = atom->v, **omega = atom->omega;
  const double *radius = atom->radius, *rmass = atom->rmass;
  const double Rb = std::min(radius[i], radius[j]);
  const double R = Rb * (hertz() ? core : 1.0);
  if (rod_far(i, m, j, R)) return 0;
  vf::RodTouch touch;
  if (!walls.rod_first_touch(xleg[i], x[i], xleg[j], x[j], v[i], v[j], R, touch)) return 0;
  double da[3], db[3];
  vf::sub3(x[i], xleg[i], da);
  vf::sub3(x[j], xleg[j], db);
  const double u = touch.u, s = touch.s;
  const int wall = walls.triangles()[touch.tri].wall;
  const double mi = rmass[i], mj = rmass[j];
  const double Ii = 0.4 * mi * radius[i] * radius[i], Ij = 0.4 * mj * radius[j] * radius[j];
  double vi[3], vj[3], wi[3], wj[3];
  vf::copy3(v[i], vi); vf::copy3(v[j], vj);
  vf::copy3(omega[i], wi); vf::copy3(omega[j], wj);
  double vc[3];
  for (int k = 0; k < 3; k++) vc[k] = (1.0 - u) * vi[k] + u * vj[k];
  const double vn = -vf::dot3(vc, touch.n);
  const double ms = 1.0 / vf::rod_inverse_mass(mi, mj, u);
  const double vy = vymode == VY_SPHERE ? vy_sphere
                                        : vf::yield_velocity_mass(mat.yield, estar, Rb, ms);
  int counted = 1;
  if (hertz()) {
    const int slot = rod_slot(i, (double) atom->tag[j], 1);
    double *rs = &rodstate[i][slot * NRS];
    if (rs[RVIMP] > 0.0) {
      counted = 0;
      if (!warned_core)
        error->warning(FLERR, vf_liggghts::lasting(
            "Fix wall/mesh: the rod " + num(atom->tag[i]) + "-" + num(atom->tag[j]) +
            " hit the hard core (radius " + num(core) + " R) of wall " + files[wall] + " at " +
            num(vn, 4) + " m/s while in a Hertz contact (impact speed " + num(rs[RVIMP], 4) +
            " m/s): the rebound is below e_n"));
      warned_core = 1;
    } else {
      rod_contact_start(i, (double) atom->tag[j], ms, Rb, std::max(vn, 1e-30), wall,
                        " (its hard core, within one step)");
    }
  }
  const double en = vf::restitution(vn, vy);
  const vf::ImpactResult res =
      vf::rod_impact(mi, mj, Ii, Ij, u, Rb, touch.n, vi, vj, wi, wj, en, mat.friction);
  const int bead[2] = {i, j};
  const double *dpos[2] = {da, db};
  const double *vnew[2] = {vi, vj}, *wnew[2] = {wi, wj};
  for (int e = 0; e < 2; e++) {
    const int b = bead[e];
    double *d = dbuf[b];
    for (int k = 0; k < 3; k++) {
      d[DPX + k] += s * dpos[e][k];
      d[DVX + k] += vnew[e][k] - v[b][k];
      d[DWX + k] += wnew[e][k] - omega[b][k];
    }
    d[DTAU] += (1.0 - s) * legtau[b];
    d[DCOUNT] += 1.0;
  }
  if (counted) {
    tally[4 * wall] += 1.0;
    tally[4 * files.size()] += 1.0;
  }
  tally_impulse(wall, res.J);
  return 1;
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
  msg.swap(hertz_error);
  if (comm->nprocs == 1) {
    if (!msg.empty()) vf_liggghts::all(lmp, FLERR, msg);
    return;
  }
  const int mine = msg.empty() ? comm->nprocs : comm->me;
  int first;
  MPI_Allreduce(&mine, &first, 1, MPI_INT, MPI_MIN, world);
  if (first == comm->nprocs) return;
  int len = (int) msg.size();
  MPI_Bcast(&len, 1, MPI_INT, first, world);
  msg.resize(len);
  MPI_Bcast(&msg[0], len, MPI_CHAR, first, world);
  vf_liggghts::all(lmp, FLERR, msg);
}

/* ----------------------------------------------------------------------
   hertz: the spring-dashpot on the nearest feature (vf::hertz_wall_force); at setup a bead
   that has not moved since the last evaluation gets that force again (as on LAMMPS)
------------------------------------------------------------------------- */

void FixWallMesh::contact_forces(int setup)
{
  double **x = atom->x, **v = atom->v, **f = atom->f, **omega = atom->omega,
         **torque = atom->torque;
  const double *radius = atom->radius, *rmass = atom->rmass;
  const double dt = update->dt;
  const double step = (double) update->ntimestep;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    double *fc = fcache[i];
    if (setup && vimpact[i] > 0.0) {
      int k, feat;
      double c[3];
      if (walls.nearest(x[i], radius[i], k, c, feat) >= 0.0)
        hertz_contact_start(i, vimpact[i], walls.triangles()[k].wall,
                            " (a contact carried into this run)");
    }
    if (setup && vimpact[i] > 0.0 && fc[CSTEP] == step && fc[CXX] == x[i][0] &&
        fc[CXY] == x[i][1] && fc[CXZ] == x[i][2]) {
      for (int c = 0; c < 3; c++) {
        f[i][c] += fc[CFX + c];
        torque[i][c] += fc[CTX + c];
      }
      continue;
    }
    const double R = radius[i], m = rmass[i], I = 0.4 * m * R * R;
    int k;
    double n[3], delta;
    if (!walls.bead_contact(x[i], R, n, delta, k)) {
      vimpact[i] = 0.0;
      fc[CSTEP] = -1.0;
      continue;
    }
    const int wall = walls.triangles()[k].wall;
    if (vimpact[i] == 0.0) {
      hertz_contact_start(i, std::max(-vf::dot3(v[i], n), 1e-30), wall, "");
      tally[4 * wall] += 1.0;
    }
    double F[3], tq[3];
    vf::hertz_wall_force(*damping, estar, mat.friction, R, m, I, n, delta, v[i], omega[i],
                         vimpact[i], yield_velocity(i), dt, F, tq);
    vf::add3(f[i], F, f[i]);
    vf::add3(torque[i], tq, torque[i]);
    for (int c = 0; c < 3; c++) {
      fc[CFX + c] = F[c];
      fc[CTX + c] = tq[c];
      fc[CXX + c] = x[i][c];
    }
    fc[CSTEP] = step;
    if (setup) continue;
    double J[3];
    for (int c = 0; c < 3; c++) J[c] = F[c] * dt;
    tally_impulse(wall, J);
  }
}

void FixWallMesh::hertz_contact_start(int i, double vin, int wall, const char *where)
{
  vimpact[i] = vin;
  const double R = atom->radius[i], dt = update->dt;
  const vf::HertzStart h =
      vf::hertz_start(*damping, estar, atom->rmass[i], R, vin, yield_velocity(i), core, dt);
  const std::string bead = "Fix wall/mesh: bead " + num(atom->tag[i]);
  if (h.coarse && hertz_error.empty())
    hertz_error = bead + " hits wall " + files[wall] + " at " + num(vin, 4) + " m/s" + where +
        ": its Hertz contact lasts " + num(h.tc, 3) + " s, " + num(h.tc / dt, 3) +
        " time steps of " + num(dt, 3) + " s; model hertz needs " + num(vf::HERTZ_STEPS) +
        " steps per contact: use timestep " + num(h.need, 3) + " s or smaller (or model impulse)";
  if (h.below_emin)
    vf_liggghts::one(lmp, FLERR, bead + " at " + num(vin, 4) + " m/s against wall " + files[wall] +
                     ": e_n = " + num(h.en, 4) + " is below the smallest restitution model hertz "
                     "represents (" + num(damping->emin(), 4) + "): use model impulse");
  if (h.beyond_core && !warned_core) {
    warned_core = 1;
    char fit[32];
    snprintf(fit, sizeof(fit), "%.2f", h.fit);
    const std::string cure =
        h.fit > 0.0 ? "core " + std::string(fit) + " or smaller, or model impulse" : "model impulse";
    error->warning(FLERR, vf_liggghts::lasting(
        bead + " at " + num(vin, 4) + " m/s against wall " + files[wall] + ": its Hertz overlap "
        "would reach " + num(h.top, 3) + " m, beyond the soft shell (1 - core) R = " +
        num((1.0 - core) * R, 3) + " m; the hard core takes over and the rebound is below e_n = " +
        num(h.en, 4) + ": use " + cure));
  }
}

int FixWallMesh::rod_slot(int i, double tj, int create)
{
  for (int k = 0; k < RSLOTS; k++)
    if (rodstate[i][k * NRS + RPART] == tj) return k;
  if (!create) return -1;
  for (int k = 0; k < RSLOTS; k++)
    if (rodstate[i][k * NRS + RPART] == 0.0) {
      double *rs = &rodstate[i][k * NRS];
      for (int c = 0; c < NRS; c++) rs[c] = 0.0;
      rs[RPART] = tj;
      rs[RSTEP] = -1.0;
      return k;
    }
  vf_liggghts::one(lmp, FLERR, "Fix wall/mesh: bead " + num(atom->tag[i]) + " handles more than " +
                   num(RSLOTS) + " rods in Hertz contact at once: a fiber is an unbranched chain");
}

void FixWallMesh::rod_contact_start(int i, double tj, double ms, double R, double vin, int wall,
                                    const char *where)
{
  const int slot = rod_slot(i, tj, 1);
  rodstate[i][slot * NRS + RVIMP] = vin;
  const double dt = update->dt;
  const double vy = vymode == VY_SPHERE ? vy_sphere
                                        : vf::yield_velocity_mass(mat.yield, estar, R, ms);
  const vf::HertzStart h = vf::hertz_start(*damping, estar, ms, R, vin, vy, core, dt);
  const std::string rod = "Fix wall/mesh: the rod " + num(atom->tag[i]) + "-" + num((long long) tj);
  if (h.coarse && hertz_error.empty())
    hertz_error = rod + " hits wall " + files[wall] + " at " + num(vin, 4) + " m/s" + where +
        ": its Hertz contact lasts " + num(h.tc, 3) + " s, " + num(h.tc / dt, 3) +
        " time steps of " + num(dt, 3) + " s; model hertz needs " + num(vf::HERTZ_STEPS) +
        " steps per contact: use timestep " + num(h.need, 3) + " s or smaller (or model impulse)";
  if (h.below_emin)
    vf_liggghts::one(lmp, FLERR, rod + " at " + num(vin, 4) + " m/s against wall " + files[wall] +
                     ": e_n = " + num(h.en, 4) + " is below the smallest restitution model hertz "
                     "represents (" + num(damping->emin(), 4) + "): use model impulse");
}

void FixWallMesh::rod_forces(int setup)
{
  grow_rod_buffers();
  double **x = atom->x, **v = atom->v, **omega = atom->omega;
  const double *radius = atom->radius, *rmass = atom->rmass;
  const int nlocal = atom->nlocal;
  const double dt = update->dt;
  const double step = (double) update->ntimestep;
  for (int i = 0; i < nlocal; i++) {
    legtau[i] = rodmoved[i] = 0.0;
    vf::copy3(x[i], xleg[i]);
  }
  comm->forward_comm_fix(this);
  const int nall = nlocal + atom->nghost;
  for (int i = 0; i < nall; i++)
    for (int k = 0; k < NDBUF; k++) dbuf[i][k] = 0.0;
  auto share = [&](int i, int j, double u, const double F[3], const double T[3]) {
    for (int k = 0; k < 3; k++) {
      dbuf[i][DPX + k] += (1.0 - u) * F[k];
      dbuf[i][DVX + k] += (1.0 - u) * T[k];
      dbuf[j][DPX + k] += u * F[k];
      dbuf[j][DVX + k] += u * T[k];
    }
  };
  for (int i = 0; i < nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    int seen[RSLOTS] = {0, 0};
    for (int m = 0; m < atom->num_bond[i]; m++) {
      const int j = partner(i, m);
      if (j < 0) continue;
      const int tj = atom->bond_atom[i][m];
      int slot = rod_slot(i, (double) tj, 0);
      if (slot >= 0) seen[slot] = 1;
      const double R = std::min(radius[i], radius[j]);
      const double mi = rmass[i], mj = rmass[j];
      const double Ii = 0.4 * mi * radius[i] * radius[i], Ij = 0.4 * mj * radius[j] * radius[j];
      double ubest, cbest[3];
      int kbest;
      const double dbest = walls.rod_nearest_edge(x[i], x[j], R, ubest, cbest, kbest);
      const int wall = kbest >= 0 ? walls.triangles()[kbest].wall : -1;
      double *rs = slot >= 0 ? &rodstate[i][slot * NRS] : NULL;
      if (setup && rs && rs[RVIMP] > 0.0 && kbest >= 0) {
        const double ms = 1.0 / vf::rod_inverse_mass(mi, mj, ubest);
        rod_contact_start(i, (double) tj, ms, R, rs[RVIMP], wall,
                          " (a contact carried into this run)");
      }
      if (setup && rs && rs[RVIMP] > 0.0 && rs[RSTEP] == step && rs[RXI] == x[i][0] &&
          rs[RYI] == x[i][1] && rs[RZI] == x[i][2] && rs[RXJ] == x[j][0] &&
          rs[RYJ] == x[j][1] && rs[RZJ] == x[j][2]) {
        share(i, j, rs[RU], &rs[RFX], &rs[RTX]);
        continue;
      }
      if (kbest < 0) {
        if (rs) rs[RPART] = rs[RVIMP] = 0.0;
        continue;
      }
      const double u = ubest;
      vf::RodPoint cp;
      // the axis on the edge: no direction
      if (!vf::rod_point(x[i], x[j], v[i], v[j], omega[i], omega[j], mi, mj, Ii, Ij, u, cbest,
                         dbest, R, cp))
        continue;
      const double ms = cp.m;
      const double vn = vf::dot3(cp.v, cp.n);
      if (!rs || rs[RVIMP] == 0.0) {
        rod_contact_start(i, (double) tj, ms, R, std::max(-vn, 1e-30), wall, "");
        slot = rod_slot(i, (double) tj, 0);
        seen[slot] = 1;
        rs = &rodstate[i][slot * NRS];
        tally[4 * wall] += 1.0;
        tally[4 * files.size()] += 1.0;
      }
      const double vy = vymode == VY_SPHERE ? vy_sphere
                                            : vf::yield_velocity_mass(mat.yield, estar, R, ms);
      double F[3], T[3];
      vf::hertz_wall_force(*damping, estar, mat.friction, R, ms, cp.I, cp.n, cp.delta, cp.v, cp.w,
                           rs[RVIMP], vy, dt, F, T);
      share(i, j, u, F, T);
      rs[RU] = u;
      for (int k = 0; k < 3; k++) {
        rs[RFX + k] = F[k];
        rs[RTX + k] = T[k];
        rs[RXI + k] = x[i][k];
        rs[RXJ + k] = x[j][k];
      }
      rs[RSTEP] = step;
      if (!setup) {
        double J[3];
        for (int k = 0; k < 3; k++) J[k] = F[k] * dt;
        tally_impulse(wall, J);
      }
    }
    for (int k = 0; k < RSLOTS; k++)
      if (!seen[k]) rodstate[i][k * NRS + RPART] = rodstate[i][k * NRS + RVIMP] = 0.0;
  }
  comm->reverse_comm_fix(this);
  for (int i = 0; i < nlocal; i++)
    for (int k = 0; k < 3; k++) {
      atom->f[i][k] += dbuf[i][DPX + k];
      atom->torque[i][k] += dbuf[i][DVX + k];
    }
}

/* ---------------------------------------------------------------------- */

double FixWallMesh::compute_scalar()
{
  MPI_Allreduce(tally.data(), tally_all.data(), (int) tally.size(), MPI_DOUBLE, MPI_SUM, world);
  double s = 0.0;
  for (size_t w = 0; w < files.size(); w++) s += tally_all[4 * w];
  return s;
}

double FixWallMesh::compute_vector(int n)
{
  const int nt = (int) tally.size();
  if (n == nt) return wall_time;
  if (n == nt + 1)
    return motion.rotating() ? 2.0 * vf::PI * wall_time / motion.period()
                             : vf::len3(motion.velocity()) * wall_time;
  MPI_Allreduce(tally.data(), tally_all.data(), (int) tally.size(), MPI_DOUBLE, MPI_SUM, world);
  return tally_all[n];
}

/* ----------------------------------------------------------------------
   restart files: as on LAMMPS, the number of walls and of triangles, the summed tallies and the
   walls' time; per bead its hertz contact (impact speed, last force) and its rods' contacts
------------------------------------------------------------------------- */

void FixWallMesh::write_restart(FILE *fp)
{
  MPI_Allreduce(tally.data(), tally_all.data(), (int) tally.size(), MPI_DOUBLE, MPI_SUM, world);
  std::vector<double> list;
  list.push_back(-(double) files.size());
  list.push_back(-(double) walls.triangles().size() - 1.0);
  list.insert(list.end(), tally_all.begin(), tally_all.end());
  list.push_back(wall_time);
  if (comm->me == 0) {
    const int size = (int) (list.size() * sizeof(double));
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list.data(), sizeof(double), list.size(), fp);
  }
}

void FixWallMesh::restart(char *buf)
{
  double head[NGLOBAL];
  memcpy(head, buf, sizeof(head));
  const int nwall = (int) std::fabs(head[0]);
  const long long ntri = (long long) (-head[1] - 1.0);
  if (head[0] >= 0.0 || head[1] >= 0.0)
    vf_liggghts::all(lmp, FLERR, std::string("Fix wall/mesh ") + id + ": the restart file holds "
                     "the fix's state in an older layout");
  if (nwall != (int) files.size())
    vf_liggghts::all(lmp, FLERR, std::string("Fix wall/mesh ") + id + ": the restart file holds "
                     "the tallies of " + num(nwall) + " walls, the fix has " +
                     num((long long) files.size()) + ": give the same STL files in the same order");
  if (ntri != (long long) walls.triangles().size() && comm->me == 0)
    error->warning(FLERR, vf_liggghts::lasting(
        std::string("Fix wall/mesh ") + id + ": the walls had " + num(ntri) + " triangles when "
        "the restart file was written, now " + num((long long) walls.triangles().size())));
  // the whole sum goes to rank 0: compute_scalar/vector add up the ranks' tallies
  std::fill(tally.begin(), tally.end(), 0.0);
  if (comm->me == 0) memcpy(tally.data(), buf + sizeof(head), tally.size() * sizeof(double));
  memcpy(&wall_time, buf + sizeof(head) + tally.size() * sizeof(double), sizeof(double));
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
  ccount[i] = -1;
  for (int k = 0; k < RCSLOTS; k++) rodclear[i][k * NRC + vf::WallSweep::RCTAG] = 0.0;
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
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->mask[i] & groupbit)
      vf::step_to_body(motion, frame_R, t0, t1, update->dt, atom->x[i], atom->v[i],
                       atom->omega[i], fsave[i]);
}

void FixWallMesh::step_to_world(double t1)
{
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->mask[i] & groupbit)
      vf::step_to_world(motion, frame_R, t1, atom->x[i], atom->v[i], atom->omega[i], fsave[i]);
  if (motion.rotating()) motion.rotation(0.0, frame_R);
}

void FixWallMesh::instant_to_body(double t)
{
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  motion.rotation(t, frame_R);
  for (int i = 0; i < nall; i++)
    if (atom->mask[i] & groupbit)
      vf::instant_to_body(motion, frame_R, t, atom->x[i], atom->v[i], atom->omega[i],
                          i < nlocal ? atom->f[i] : NULL, i < nlocal ? atom->torque[i] : NULL,
                          fsave[i]);
}

void FixWallMesh::instant_to_world()
{
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  for (int i = 0; i < nall; i++)
    if (atom->mask[i] & groupbit)
      vf::instant_to_world(motion, frame_R, atom->x[i], atom->v[i], atom->omega[i],
                           i < nlocal ? atom->f[i] : NULL, i < nlocal ? atom->torque[i] : NULL,
                           fsave[i]);
  motion.rotation(0.0, frame_R);
}

void FixWallMesh::tally_impulse(int wall, const double J[3], const double (*R)[3])
{
  double *tw = &tally[4 * wall];
  if (motion.rotating()) {
    double Jw[3];
    vf::rotate_vector(R ? R : frame_R, J, Jw);
    for (int k = 0; k < 3; k++) tw[1 + k] -= Jw[k];
    return;
  }
  for (int k = 0; k < 3; k++) tw[1 + k] -= J[k];
}
