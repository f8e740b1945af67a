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
#include "update.h"
#include "utils.h"

#include "vec3.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <mpi.h>

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {
constexpr int MAXBOUNCE = 32;    // impacts of one bead within one step before it is stopped
constexpr int NGLOBAL = 2;       // restart_global header: number of walls, number of triangles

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
    scale(1.0), core(0.5), estar(0.0), vy_sphere(0.0), rmax(0.0), index_built(0), rods(1),
    rods_active(0), warned_core(0), nmax_v(0), vimpact(nullptr), fcache(nullptr), nmax_rod(0), xleg(nullptr),
    legtau(nullptr), dbuf(nullptr), rodmoved(nullptr), rodstate(nullptr), skin(0.0), nmax_c(0),
    usecache(1), ccount(nullptr), clist(nullptr), cdist(nullptr), cref(nullptr), rodclear(nullptr), travel(nullptr),
    wall_time(0.0), nmax_f(0), fsave(nullptr)
{
  if (narg < 4) vf_lammps::missing_args(FLERR, "fix wall/mesh", error);

  int iarg = 3;
  while (iarg < narg && is_stl(arg[iarg])) files.emplace_back(arg[iarg++]);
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
      mat.friction = num(iarg + 1);
      if (mat.friction < 0.0)
        error->all(FLERR, "Fix wall/mesh friction must be >= 0, got {}", arg[iarg + 1]);
      iarg += 2;
    } else if (key == "vy") {
      need(1);
      const std::string m = arg[iarg + 1];
      if (m == "sphere") vymode = VY_SPHERE;
      else if (m == "mass") vymode = VY_MASS;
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

  rodedge = vf::rod_edges(tri);
  rodbox.assign(6 * tri.size(), 0.0);
  for (size_t t = 0; t < tri.size(); t++) {
    if (!rodedge[3 * t] && !rodedge[3 * t + 1] && !rodedge[3 * t + 2]) {
      rodbox[6 * t] = 1.0;    // empty box: lo > hi
      rodbox[6 * t + 3] = -1.0;
      continue;
    }
    for (int c = 0; c < 3; c++) {
      rodbox[6 * t + c] = std::min({tri[t].v[0][c], tri[t].v[1][c], tri[t].v[2][c]});
      rodbox[6 * t + 3 + c] = std::max({tri[t].v[0][c], tri[t].v[1][c], tri[t].v[2][c]});
    }
  }

  estar = vf::equivalent_modulus(mat);
  vy_sphere = vf::yield_velocity_sphere(mat.yield, estar, mat.rho);
  if (hertz()) damping = std::make_unique<vf::HertzDamping>();

  // per wall: impacts and impulse (x, y, z); then the rod impacts of all walls
  tally.assign(4 * files.size() + 1, 0.0);
  tally_all.assign(4 * files.size() + 1, 0.0);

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
  index.build(tri, 2.0 * rmax);
  index_built = 1;
  if (comm->me == 0)
    utils::logmesg(lmp, "fix wall/mesh: {} triangles in {} bins of {:.4g} m\n", tri.size(),
                   index.nbins(), index.bin_size());
}

/* ---------------------------------------------------------------------- */

double FixWallMesh::yield_velocity(int i) const
{
  if (vymode == VY_SPHERE) return vy_sphere;
  return vf::yield_velocity_mass(mat.yield, estar, atom->radius[i], atom->rmass[i]);
}

/* ----------------------------------------------------------------------
   nearest triangle within `range` of p: returns its distance (or -1), index k, point c
------------------------------------------------------------------------- */

double FixWallMesh::nearest(const double p[3], double range, int &k, double c[3], int &feature)
{
  const double lo[3] = {p[0] - range, p[1] - range, p[2] - range};
  const double hi[3] = {p[0] + range, p[1] + range, p[2] + range};
  index.query(lo, hi, cand);
  double best = -1.0;
  k = -1;
  for (int t : cand) {
    double q[3];
    int f;
    const double d2 = vf::closest_point(tri[t], p, q, f);
    if (d2 <= range * range && (best < 0.0 || d2 < best)) {
      best = d2;
      k = t;
      feature = f;
      vf::copy3(q, c);
    }
  }
  return best < 0.0 ? -1.0 : std::sqrt(best);
}

/* ----------------------------------------------------------------------
   refuse beads that overlap a wall or sit behind it (normals point into the fluid)
------------------------------------------------------------------------- */

void FixWallMesh::check_start()
{
  double **x = atom->x;
  const int nlocal = atom->nlocal;
  // mesh extent: the search for the nearest triangle widens up to it
  double lo[3], hi[3], ext[3];
  vf::bounding_box(tri, lo, hi);
  vf::sub3(hi, lo, ext);
  const double diag = vf::len3(ext);
  double bad = 1e300, info[6] = {0, 0, 0, 0, 0, 0};    // x y z distance radius kind
  for (int i = 0; i < nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    if (vimpact[i] > 0.0) continue;    // in a hertz contact (a later run, or a restart)
    int k, feat;
    double c[3], d = -1.0;
    for (double range = std::max(2.0 * rmax, index.bin_size()); d < 0.0 && range < 4.0 * diag;
         range *= 2.0)
      d = nearest(x[i], range, k, c, feat);
    if (d < 0.0) continue;
    const double R = atom->radius[i];
    int kind = 0;
    if (d < R * (1.0 - 1e-9)) kind = 1;
    else {
      // side: face normal, or the mean normal of all equally near triangles at an edge/vertex
      double nsum[3] = {0, 0, 0};
      for (int t : cand) {
        double q[3];
        int f;
        const double d2 = vf::closest_point(tri[t], x[i], q, f);
        if (std::sqrt(d2) <= d * (1.0 + 1e-9) + 1e-15) vf::axpy3(1.0, tri[t].n, nsum);
      }
      double g[3];
      vf::sub3(x[i], c, g);
      if (vf::dot3(g, nsum) < 0.0) kind = 2;
    }
    if (kind && (double) atom->tag[i] < bad) {
      bad = (double) atom->tag[i];
      info[0] = x[i][0]; info[1] = x[i][1]; info[2] = x[i][2];
      info[3] = d; info[4] = R; info[5] = kind + 10.0 * tri[k].wall;
    }
  }
  double badall;
  MPI_Allreduce(&bad, &badall, 1, MPI_DOUBLE, MPI_MIN, world);
  if (badall == 1e300) return;
  double mine[6] = {0, 0, 0, 0, 0, 0}, all[6];
  if (bad == badall) std::copy(info, info + 6, mine);
  MPI_Allreduce(mine, all, 6, MPI_DOUBLE, MPI_SUM, world);
  const int kind = (int) std::lround(all[5]) % 10, wall = (int) std::lround(all[5]) / 10;
  if (kind == 1)
    error->all(FLERR,
               "Fix wall/mesh: bead {} at ({:.6g}, {:.6g}, {:.6g}) starts inside wall {}: it "
               "overlaps a triangle (distance {:.6g} < radius {:.6g})",
               (long) badall, all[0], all[1], all[2], files[wall], all[3], all[4]);
  error->all(FLERR,
             "Fix wall/mesh: bead {} at ({:.6g}, {:.6g}, {:.6g}) starts inside wall {}: it is "
             "behind the triangles (their normals point into the fluid); use 'check no' to allow",
             (long) badall, all[0], all[1], all[2], files[wall]);
}

/* ----------------------------------------------------------------------
   refuse rods whose axis starts across a wall edge (closer than 0.99 of the capsule radius,
   hertz: of its hard core, at a point inside the rod); ghosts are current at setup
------------------------------------------------------------------------- */

void FixWallMesh::check_rods_start()
{
  double **x = atom->x;
  const tagint *tag = atom->tag;
  double bad = 1e300, info[4] = {0, 0, 0, 0};    // other bead, distance, radius, wall
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    for (int m = 0; m < atom->num_bond[i]; m++) {
      if (atom->bond_type[i][m] <= 0) continue;
      const tagint tj = atom->bond_atom[i][m];
      if (!force->newton_bond && tag[i] > tj) continue;
      int j = atom->map(tj);
      if (j < 0) continue;    // reported by the first step
      j = domain->closest_image(i, j);
      if (!(atom->mask[j] & groupbit)) continue;
      const double R = std::min(atom->radius[i], atom->radius[j]) * (hertz() ? core : 1.0);
      double lo[3], hi[3];
      for (int c = 0; c < 3; c++) {
        lo[c] = std::min(x[i][c], x[j][c]) - R;
        hi[c] = std::max(x[i][c], x[j][c]) + R;
      }
      index.query(lo, hi, cand);
      for (int t : cand)
        for (int e = 0; e < 3; e++) {
          if (!rodedge[3 * t + e]) continue;
          double u, w;
          const double d =
              std::sqrt(vf::segment_segment(x[i], x[j], tri[t].v[e], tri[t].v[(e + 1) % 3], u, w));
          if (d < 0.99 * R && u > 1e-6 && u < 1.0 - 1e-6 && (double) tag[i] < bad) {
            bad = (double) tag[i];
            info[0] = (double) tj; info[1] = d; info[2] = R; info[3] = tri[t].wall;
          }
        }
    }
  }
  double badall;
  MPI_Allreduce(&bad, &badall, 1, MPI_DOUBLE, MPI_MIN, world);
  if (badall == 1e300) return;
  double mine[4] = {0, 0, 0, 0}, all[4];
  if (bad == badall) std::copy(info, info + 4, mine);
  MPI_Allreduce(mine, all, 4, MPI_DOUBLE, MPI_SUM, world);
  error->all(FLERR,
             "Fix wall/mesh: the rod from bead {} to bead {} starts across an edge of wall {}: its "
             "axis passes {:.6g} m from it, inside the rod's radius {:.6g} m; use 'check no' to "
             "allow",
             (long) badall, (long) std::lround(all[0]), files[(int) std::lround(all[3])], all[1],
             all[2]);
}

/* ---------------------------------------------------------------------- */

void FixWallMesh::setup(int /*vflag*/)
{
  if (!index_built) build_index();
  // search cache: the bead diameter as skin (lists rebuilt every ~100 steps at 6.5 m/s in the
  // nozzle scene); emptied, as the group's beads or their bonds may have changed between runs
  skin = 2.0 * rmax;
  for (int i = 0; i < atom->nlocal; i++) clear_caches(i);
  // moving walls: the checks and the contact forces in the wall's current pose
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

/* ----------------------------------------------------------------------
   swept-sphere contact over the step (seed eq. 33-40 at each impact)
------------------------------------------------------------------------- */

void FixWallMesh::post_integrate()
{
  double **x = atom->x, **v = atom->v;
  const int nlocal = atom->nlocal;
  const double dt = update->dt;
  // the wall's time: accumulated step by step (reset_timestep and a changed dt keep it)
  const double t0 = wall_time;
  wall_time += dt;
  if (motion.moving()) step_to_body(t0, wall_time);
  grow_rod_buffers();
  if (rods_active)
    for (int i = 0; i < nlocal; i++) rodmoved[i] = 0.0;

  const double rfac = hertz() ? core : 1.0;
  for (int i = 0; i < nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    double p0[3], d[3];
    vf::scale3(dt, v[i], d);
    vf::sub3(x[i], d, p0);    // start of the step: nve/sphere moved the bead by dt v
    // fast path (bead_candidates without a candidate): the nearest triangle of the bead's
    // list is out of reach of the whole step
    if (ccount[i] >= 0) {
      double a[3], b[3];
      vf::sub3(p0, cref[i], a);
      vf::sub3(x[i], cref[i], b);
      const double r2 = std::max(vf::dot3(a, a), vf::dot3(b, b));
      const double reach = (atom->radius[i] * rfac + std::sqrt(r2)) * (1.0 + 1e-9);
      if (r2 <= skin * skin && vf::dot3(d, d) <= skin * skin &&
          (ccount[i] == 0 || cdist[i][0] > reach)) {
        vf::add3(p0, d, x[i]);    // as sweep_bead: the end of the free step from p0
        travel[i] += std::sqrt(vf::dot3(d, d));
        if (rods_active) {
          vf::copy3(p0, xleg[i]);
          legtau[i] = 1.0;
        }
        continue;
      }
    }
    sweep_bead(i, p0, 1.0);
  }
  if (rods_active) rod_contacts();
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
   candidate triangles (into cand) for the sweep of bead i from p0 over d with radius R: a
   superset of the triangles the sphere can touch. The bead's list holds the triangles within
   radius + skin of its reference position x_r, with their distances d_t from it; every point of
   the path lies within r = max(|p0 - x_r|, |p0 + d - x_r|) of x_r, so a triangle with
   d_t > R + r cannot be touched. The list is rebuilt at p0 when r passes the skin (as a
   neighbour list); a step longer than the skin, or a bead with more than KMAX triangles in
   reach, uses the grid index directly.
------------------------------------------------------------------------- */

void FixWallMesh::bead_candidates(int i, const double p0[3], const double d[3], double R)
{
  double p1[3];
  vf::add3(p0, d, p1);
  const double dlen = vf::len3(d);
  auto from_list = [&](double r) {
    const double reach = (R + r) * (1.0 + 1e-9);
    cand.clear();
    for (int k = 0; k < ccount[i] && cdist[i][k] <= reach; k++) cand.push_back(clist[i][k]);
  };
  if (usecache && dlen <= skin) {
    if (ccount[i] != -1) {
      double a[3], b[3];
      vf::sub3(p0, cref[i], a);
      vf::sub3(p1, cref[i], b);
      const double r = std::sqrt(std::max(vf::dot3(a, a), vf::dot3(b, b)));
      if (r > skin) ccount[i] = -1;    // moved out of the list's reach: rebuild
      else if (ccount[i] >= 0) return from_list(r);
    }
    if (ccount[i] == -1) {
      // rebuild at p0: all triangles within radius + skin, nearest first
      vf::copy3(p0, cref[i]);
      const double rl = (atom->radius[i] + skin) * (1.0 + 1e-8);
      const double lo[3] = {p0[0] - rl, p0[1] - rl, p0[2] - rl};
      const double hi[3] = {p0[0] + rl, p0[1] + rl, p0[2] + rl};
      index.query(lo, hi, cand);
      int n = 0;
      for (int t : cand) {
        double q[3];
        int f;
        const double dd = std::sqrt(vf::closest_point(tri[t], p0, q, f));
        if (dd > rl) continue;
        if (n == KMAX) {    // too many: the grid index until the bead has moved the skin
          n = -2;
          break;
        }
        int k = n++;
        for (; k > 0 && cdist[i][k - 1] > dd; k--) {
          cdist[i][k] = cdist[i][k - 1];
          clist[i][k] = clist[i][k - 1];
        }
        cdist[i][k] = dd;
        clist[i][k] = t;
      }
      ccount[i] = n;
      if (n >= 0) return from_list(dlen);
    }
  }
  double lo[3], hi[3];
  for (int c = 0; c < 3; c++) {
    lo[c] = std::min(p0[c], p1[c]) - R;
    hi[c] = std::max(p0[c], p1[c]) + R;
  }
  index.query(lo, hi, cand);
}

/* ----------------------------------------------------------------------
   true if the rod of bond slot m of bead i (to bead j, radius R) cannot touch a rod edge in
   this step. The rod's axis stays in the hull of its beads' legs, so within h (the largest
   distance of the four leg ends from the rod's reference point c) of c; the cached clearance
   is a lower bound of the distance from c to every rod edge. The margin keeps every case in
   which sweep_capsule_edge could report a touch (gap below its tolerance, or 200 advances of
   less than 1/150 of the step) on the full test, so skipping changes no result.
------------------------------------------------------------------------- */

bool FixWallMesh::rod_far(int i, int m, int j, double R)
{
  if (!usecache || m >= RCSLOTS) return false;
  double *rc = &rodclear[i][m * NRC];
  const double *pt[4] = {xleg[i], atom->x[i], xleg[j], atom->x[j]};
  double da[3], db[3];
  vf::sub3(pt[1], pt[0], da);
  vf::sub3(pt[3], pt[2], db);
  const double v2 = std::max(vf::dot3(da, da), vf::dot3(db, db));    // largest leg, squared
  auto spread = [&](const double c[3]) {
    double h2 = 0.0;
    for (auto p : pt) {
      double g[3];
      vf::sub3(p, c, g);
      h2 = std::max(h2, vf::dot3(g, g));
    }
    return std::sqrt(h2);
  };
  const double tj = (double) atom->tag[j];
  if (rc[RCTAG] == tj) {
    // no point of either bead's path has moved farther from c than its path length since the
    // reference (travel), so the axis stays within RHALF + grow of c
    const double grow = std::max(travel[i] - rc[RTI], travel[j] - rc[RTJ]);
    if (grow >= 0.0) {
      // far: the gap left, clear - RHALF - grow - R, exceeds both margins (without a sqrt)
      const double slack = rc[RCLEAR] * (1.0 - 1e-9) - rc[RHALF] - grow - R;
      if (slack > 2e-6 * R && v2 < 22500.0 * slack * slack) return true;
      if (grow <= skin) return false;    // near an edge, not moved enough to rebuild
    }
  }
  const double gmin = std::max(2e-6 * R, std::sqrt(v2) / 150.0);
  double c[3];
  for (int k = 0; k < 3; k++) c[k] = 0.25 * (pt[0][k] + pt[1][k] + pt[2][k] + pt[3][k]);
  const double h = spread(c);
  const double S = h + R + skin;
  const double lo[3] = {c[0] - S, c[1] - S, c[2] - S}, hi[3] = {c[0] + S, c[1] + S, c[2] + S};
  index.query(lo, hi, cand);
  double clear = S;    // the grid lists every triangle within S of c
  for (int t : cand) {
    const double *bx = &rodbox[6 * t];
    if (bx[0] > hi[0] || bx[3] < lo[0] || bx[1] > hi[1] || bx[4] < lo[1] || bx[2] > hi[2] ||
        bx[5] < lo[2])
      continue;
    for (int e = 0; e < 3; e++) {
      if (!rodedge[3 * t + e]) continue;
      clear = std::min(clear, std::sqrt(vf::point_segment(c, tri[t].v[e], tri[t].v[(e + 1) % 3])));
    }
  }
  vf::copy3(c, rc);
  rc[RCLEAR] = clear;
  rc[RHALF] = h;
  rc[RCTAG] = tj;
  rc[RTI] = travel[i];
  rc[RTJ] = travel[j];
  return h + R + gmin < clear * (1.0 - 1e-9);
}

/* ----------------------------------------------------------------------
   one bead from p0 over the fraction tau of the step with its velocity, impacts on the way;
   sets x and (rods) the start and fraction of the last straight leg
------------------------------------------------------------------------- */

void FixWallMesh::sweep_bead(int i, double p0[3], double tau)
{
  double **x = atom->x, **v = atom->v, **omega = atom->omega;
  const double *radius = atom->radius, *rmass = atom->rmass;
  const double dt = update->dt;
  {
    const double R = radius[i] * (hertz() ? core : 1.0);
    const double m = rmass[i], I = 0.4 * m * radius[i] * radius[i];
    double d[3];
    int nb = 0;
    for (; nb < MAXBOUNCE && tau > 0.0; nb++) {
      vf::scale3(dt * tau, v[i], d);
      travel[i] += vf::len3(d);    // each leg swept (an upper bound of the path)
      bead_candidates(i, p0, d, R);
      double sbest = 2.0;
      int kbest = -1;
      for (int t : cand) {
        double s;
        // the first touch; of equal ones the lowest triangle (whatever the candidates' order)
        if (vf::sweep_sphere(tri[t], p0, d, R, s) && (s < sbest || (s == sbest && t < kbest))) {
          sbest = s;
          kbest = t;
        }
      }
      if (kbest < 0) break;
      double pc[3], c[3], n[3];
      vf::copy3(p0, pc);
      vf::axpy3(sbest, d, pc);
      int feat;
      vf::closest_point(tri[kbest], pc, c, feat);
      vf::sub3(pc, c, n);
      if (vf::normalize3(n) <= 0.0) {
        vf::copy3(tri[kbest].n, n);
        if (vf::dot3(d, n) > 0.0) vf::scale3(-1.0, n, n);
      }
      // a turning wall: the impact acts on the velocity relative to the wall at the touch
      double Rc[3][3], vkeep[3], wkeep[3], vin[3], win[3];
      const bool turning = motion.rotating();
      if (turning)
        touch_velocity(i, step_t0 + dt * (1.0 - tau + sbest * tau), pc, Rc, vkeep, wkeep, vin, win);
      const double vn = -vf::dot3(v[i], n);
      double *tw = &tally[4 * tri[kbest].wall];
      if (hertz() && vimpact[i] > 0.0) {
        // the bead went through the soft shell while in a contact: counted with that contact
        if (!warned_core) {
          warned_core = 1;
          error->warning(FLERR,
                         "Fix wall/mesh: bead {} hit the hard core (radius {} R) of wall {} at "
                         "{:.4g} m/s while in a Hertz contact (impact speed {:.4g} m/s): its "
                         "overlap passed the soft shell (too fast an impact, or a corner, where "
                         "only the nearest wall acts); the rebound is below e_n",
                         (long) atom->tag[i], core, files[tri[kbest].wall], vn, vimpact[i]);
        }
      } else {
        if (hertz()) {
          // the soft shell was crossed within one step: a contact starts at the hard core
          hertz_contact_start(i, std::max(vn, 1e-30), tri[kbest].wall,
                              " (its hard core, within one step)");
        }
        tw[0] += 1.0;
      }
      const double en = vf::restitution(vn, yield_velocity(i));
      const vf::ImpactResult res = vf::impact(m, radius[i], I, n, v[i], omega[i], en, mat.friction);
      if (turning) touch_done(i, Rc, vkeep, wkeep, vin, win);
      tally_impulse(tri[kbest].wall, res.J, turning ? Rc : nullptr);
      vf::copy3(pc, p0);
      tau *= (1.0 - sbest);
      if (tau <= 0.0) break;
    }
    if (nb == MAXBOUNCE) tau = 0.0;    // trapped in a corner: stay at the last contact
    vf::scale3(dt * std::max(tau, 0.0), v[i], d);
    vf::add3(p0, d, x[i]);
  }
  if (rods_active) {
    vf::copy3(p0, xleg[i]);
    legtau[i] = std::max(tau, 0.0);
  }
}

/* ----------------------------------------------------------------------
   rod-wall contact: a capsule of radius min(R_i, R_j) (hertz: times core) per rod against
   the triangle edges, which is where a rod touches a wall between its beads (against a face
   the nearest point of a straight rod is a bead). Each rod's axis is swept over the beads'
   last straight legs; at the first touch that approaches the wall at a point inside the rod
   the rod impact (vf::rod_impact) changes both beads, which go back to their poses at the touch
   and travel the rest of their legs with the new velocities (swept again as beads).
   Rods come from the bond topology: the rank that owns the bead storing the bond (newton_bond
   on; off: the bead of lower ID) handles it, the other bead may be a ghost. So that no bead
   gets two rod impulses computed from the same state, the rods are done in two colours (the
   parity of the lower bead ID: neighbouring rods of a fiber numbered along its length differ)
   and the changes of each colour's rods go to the beads' owners (reverse comm) before the next
   colour starts; the two colours are done twice, for a second touch within the step. The
   result does not depend on the number of ranks.
------------------------------------------------------------------------- */

void FixWallMesh::rod_contacts()
{
  const int nlocal = atom->nlocal;
  const tagint *tag = atom->tag;
  const int *mask = atom->mask;
  const int newton_bond = force->newton_bond;
  const bool periodic = domain->xperiodic || domain->yperiodic || domain->zperiodic;
  // the rod of bond m of bead i if this rank handles it: its other bead, else -1
  auto partner = [&](int i, int m) {
    if (atom->bond_type[i][m] <= 0) return -1;    // a broken bond is no rod
    const tagint tj = atom->bond_atom[i][m];
    if (!newton_bond && tag[i] > tj) return -1;    // stored twice: the lower ID handles it
    int j = atom->map(tj);
    if (j < 0)
      error->one(FLERR, "Fix wall/mesh: bead {} of the rod {}-{} is missing on this rank: "
                        "increase comm_modify cutoff beyond the longest rod",
                 (long) tj, (long) tag[i], (long) tj);
    if (periodic) j = domain->closest_image(i, j);    // without periodicity j is the only copy
    return (mask[j] & groupbit) ? j : -1;
  };
  // first, whether any rod can reach a rod edge in this step at all (rod_far): if none can,
  // the passes below would find no touch
  vf_lammps::forward_comm(comm, this);
  rodlist.clear();    // the rods this rank handles: bead i, bead j, bond slot m, colour, near
  int near = 0;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    for (int m = 0; m < atom->num_bond[i]; m++) {
      const int j = partner(i, m);
      if (j < 0) continue;
      const double R = std::min(atom->radius[i], atom->radius[j]) * (hertz() ? core : 1.0);
      const int isnear = rod_far(i, m, j, R) ? 0 : 1;
      near |= isnear;
      rodlist.push_back({i, j, m, (int) (std::min(tag[i], atom->bond_atom[i][m]) % 2), isnear});
    }
  }
  int anynear = near;
  if (comm->nprocs > 1) MPI_Allreduce(&near, &anynear, 1, MPI_INT, MPI_MAX, world);
  if (!anynear) return;

  int nmoved = 0;    // beads changed by rod impacts in the first round, on this rank
  for (int pass = 0; pass < 4; pass++) {
    const int colour = pass % 2;
    if (pass == 2) {
      // no rod impact anywhere in the first round: the second would find none either
      int any = nmoved;
      if (comm->nprocs > 1) MPI_Allreduce(&nmoved, &any, 1, MPI_INT, MPI_MAX, world);
      if (any == 0) break;
    }
    if (pass > 0) vf_lammps::forward_comm(comm, this);    // pass 0: the ghosts are current from above
    const int nall = nlocal + atom->nghost;
    if (nall > 0) memset(&dbuf[0][0], 0, sizeof(double) * NDBUF * nall);
    for (const auto &rod : rodlist) {
      if (rod[3] != colour) continue;
      const int i = rod[0], j = rod[1];
      const bool moved = rodmoved[i] != 0.0 || rodmoved[j] != 0.0;
      // second round: only rods a first-round impact changed (the others would repeat it)
      if (pass >= 2 && !moved) continue;
      // far from every rod edge at the start of the step, and neither bead changed since
      if (!moved && !rod[4]) continue;
      rod_one(i, j, rod[2]);
    }
    vf_lammps::reverse_comm(comm, this);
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
        // two rods of one colour touched this bead (IDs not in fiber order): it stays
        vf::copy3(xleg[i], p0);
        tau = 0.0;
      }
      sweep_bead(i, p0, tau);
    }
  }
}

/* ----------------------------------------------------------------------
   the rod from bead i (owned) to bead j (owned or ghost): first approaching touch, impulse
   into dbuf; returns 1 if there was one
------------------------------------------------------------------------- */

int FixWallMesh::rod_one(int i, int j, int m)
{
  double **x = atom->x, **v = atom->v, **omega = atom->omega;
  const double *radius = atom->radius, *rmass = atom->rmass;
  const double Rb = std::min(radius[i], radius[j]);
  const double R = Rb * (hertz() ? core : 1.0);
  if (rod_far(i, m, j, R)) return 0;
  double da[3], db[3];
  vf::sub3(x[i], xleg[i], da);
  vf::sub3(x[j], xleg[j], db);
  double lo[3], hi[3];
  for (int c = 0; c < 3; c++) {
    lo[c] = std::min({xleg[i][c], xleg[j][c], x[i][c], x[j][c]}) - R;
    hi[c] = std::max({xleg[i][c], xleg[j][c], x[i][c], x[j][c]}) + R;
  }
  index.query(lo, hi, cand);
  const double tol = 1e-6 * R;
  for (int c = 0; c < 3; c++) {
    lo[c] -= tol;
    hi[c] += tol;
  }
  double sbest = 2.0, ubest = 0.0, nbest[3] = {0, 0, 0};
  int kbest = -1;
  for (int t : cand) {
    const double *bx = &rodbox[6 * t];
    if (bx[0] > hi[0] || bx[3] < lo[0] || bx[1] > hi[1] || bx[4] < lo[1] || bx[2] > hi[2] ||
        bx[5] < lo[2])
      continue;    // no rod edge, or out of the rod's reach
    for (int e = 0; e < 3; e++) {
      if (!rodedge[3 * t + e]) continue;
      const double *p = tri[t].v[e], *q = tri[t].v[(e + 1) % 3];
      double s, u, w;
      if (!vf::sweep_capsule_edge(xleg[i], xleg[j], da, db, p, q, R, tol, s, u, w)) continue;
      if (s >= sbest) continue;
      // a touch near a rod end is the bead's (its sweep handles it)
      if (u <= 1e-6 || u >= 1.0 - 1e-6) continue;
      double a[3], c[3], n[3];
      for (int k = 0; k < 3; k++) {
        a[k] = (1.0 - u) * (xleg[i][k] + s * da[k]) + u * (xleg[j][k] + s * db[k]);
        c[k] = p[k] + w * (q[k] - p[k]);
      }
      vf::sub3(a, c, n);
      if (vf::normalize3(n) <= 0.0) continue;    // the axis on the edge: no direction
      double vc[3];
      for (int k = 0; k < 3; k++) vc[k] = (1.0 - u) * v[i][k] + u * v[j][k];
      if (vf::dot3(vc, n) >= 0.0) continue;    // separating: no impulse
      sbest = s;
      ubest = u;
      vf::copy3(n, nbest);
      kbest = t;
    }
  }
  if (kbest < 0) return 0;
  const double u = ubest, s = sbest;
  const double mi = rmass[i], mj = rmass[j];
  const double Ii = 0.4 * mi * radius[i] * radius[i], Ij = 0.4 * mj * radius[j] * radius[j];
  double vi[3], vj[3], wi[3], wj[3];
  vf::copy3(v[i], vi); vf::copy3(v[j], vj);
  vf::copy3(omega[i], wi); vf::copy3(omega[j], wj);
  double vc[3];
  for (int k = 0; k < 3; k++) vc[k] = (1.0 - u) * vi[k] + u * vj[k];
  const double vn = -vf::dot3(vc, nbest);
  const double ms = 1.0 / vf::rod_inverse_mass(mi, mj, u);
  const double vy = vymode == VY_SPHERE ? vy_sphere
                                        : vf::yield_velocity_mass(mat.yield, estar, Rb, ms);
  int counted = 1;
  if (hertz()) {
    const int slot = rod_slot(i, (double) atom->tag[j], 1);
    double *rs = &rodstate[i][slot * NRS];
    if (rs[RVIMP] > 0.0) {
      // through the soft shell while in a contact: counted with that contact
      counted = 0;
      if (!warned_core) {
        warned_core = 1;
        error->warning(FLERR,
                       "Fix wall/mesh: the rod {}-{} hit the hard core (radius {} R) of wall {} at "
                       "{:.4g} m/s while in a Hertz contact (impact speed {:.4g} m/s): the rebound "
                       "is below e_n",
                       (long) atom->tag[i], (long) atom->tag[j], core, files[tri[kbest].wall], vn,
                       rs[RVIMP]);
      }
    } else {
      rod_contact_start(i, (double) atom->tag[j], ms, Rb, std::max(vn, 1e-30), tri[kbest].wall,
                        " (its hard core, within one step)");
    }
  }
  const double en = vf::restitution(vn, vy);
  const vf::ImpactResult res =
      vf::rod_impact(mi, mj, Ii, Ij, u, Rb, nbest, vi, vj, wi, wj, en, mat.friction);
  // changes: both beads back to their poses at the touch, the rest of their legs to go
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
  double *tw = &tally[4 * tri[kbest].wall];
  if (counted) {
    tw[0] += 1.0;
    tally[4 * files.size()] += 1.0;
  }
  tally_impulse(tri[kbest].wall, res.J);
  return 1;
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
  msg.swap(hertz_error);    // a later run starts clean
  if (comm->nprocs == 1) {
    if (!msg.empty()) error->all(FLERR, msg);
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
  error->all(FLERR, msg);
}

/* ----------------------------------------------------------------------
   soft Hertz spring-dashpot on the nearest feature, same e_n as the impulse model.
   At a run's setup (setup = 1) no time passes: the impulse is not tallied, and a bead that has
   not moved since the last evaluation (same step, same position: a following run or a
   restart) gets the force of that evaluation again. Recomputing it would use the velocity at
   the end of the step instead of the half-step velocity the step used, and change the
   trajectory.
------------------------------------------------------------------------- */

void FixWallMesh::contact_forces(int setup)
{
  double **x = atom->x, **v = atom->v, **f = atom->f, **omega = atom->omega,
         **torque = atom->torque;
  const double *radius = atom->radius, *rmass = atom->rmass;
  const int nlocal = atom->nlocal;
  const double dt = update->dt;
  const double step = (double) update->ntimestep;
  for (int i = 0; i < nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    double *fc = fcache[i];
    // a contact recorded by an earlier run (or a restart): check it against this run's step
    if (setup && vimpact[i] > 0.0) {
      int k, feat;
      double c[3];
      if (nearest(x[i], radius[i], k, c, feat) >= 0.0)
        hertz_contact_start(i, vimpact[i], tri[k].wall, " (a contact carried into this run)");
    }
    if (setup && vimpact[i] > 0.0 && fc[CSTEP] == step && fc[CXX] == x[i][0] &&
        fc[CXY] == x[i][1] && fc[CXZ] == x[i][2]) {
      for (int c2 = 0; c2 < 3; c2++) {
        f[i][c2] += fc[CFX + c2];
        torque[i][c2] += fc[CTX + c2];
      }
      continue;
    }
    const double R = radius[i], m = rmass[i], I = 0.4 * m * R * R;
    int k, feat;
    double c[3];
    const double dist = nearest(x[i], R, k, c, feat);
    if (dist < 0.0 || dist >= R) {
      vimpact[i] = 0.0;
      fc[CSTEP] = -1.0;
      continue;
    }
    double n[3];
    vf::sub3(x[i], c, n);
    if (vf::normalize3(n) <= 0.0) vf::copy3(tri[k].n, n);
    const double delta = R - dist;
    const double vn = vf::dot3(v[i], n);
    if (vimpact[i] == 0.0) {    // a new contact: its impact speed sets e_n
      hertz_contact_start(i, std::max(-vn, 1e-30), tri[k].wall, "");
      double *tw = &tally[4 * tri[k].wall];
      tw[0] += 1.0;
    }
    const double en = vf::restitution(vimpact[i], yield_velocity(i));
    const double kn = vf::hertz_stiffness(estar, R);
    // never pulls: the clamped force is also the friction's normal force
    const double Fn = vf::hertz_normal_force(kn, m, damping->alpha(en), delta, vn);
    // Coulomb friction on the slip of the contact point, capped to stop the slip in one step
    double rc[3], ut[3], Ft[3];
    const double slip = vf::contact_slip(R, n, v[i], omega[i], rc, ut);
    vf::coulomb_force(Fn, mat.friction, slip, ut, 1.0 / m + R * R / I, dt, Ft);
    double F[3];
    for (int c2 = 0; c2 < 3; c2++) F[c2] = Fn * n[c2] + Ft[c2];
    vf::add3(f[i], F, f[i]);
    double tq[3];
    vf::cross3(rc, Ft, tq);
    vf::add3(torque[i], tq, torque[i]);
    for (int c2 = 0; c2 < 3; c2++) {
      fc[CFX + c2] = F[c2];
      fc[CTX + c2] = tq[c2];
      fc[CXX + c2] = x[i][c2];
    }
    fc[CSTEP] = step;
    if (setup) continue;
    double J[3];
    for (int c2 = 0; c2 < 3; c2++) J[c2] = F[c2] * dt;
    tally_impulse(tri[k].wall, J);
  }
}

/* ----------------------------------------------------------------------
   hertz: a contact starts (or is carried into a run) at normal speed vin. Records vin, which
   sets e_n for the whole contact, and stops if the step does not resolve the contact time
   t_c = 2.87 (m^2 / (R E*^2 V))^(1/5) in HERTZ_STEPS steps: an unresolved spring-dashpot
   creates energy. Warns (once a run) if the overlap would reach the hard core.
------------------------------------------------------------------------- */

void FixWallMesh::hertz_contact_start(int i, double vin, int wall, const char *where)
{
  vimpact[i] = vin;
  const double R = atom->radius[i], m = atom->rmass[i], dt = update->dt;
  const double tc = vf::hertz_contact_time(m, R, estar, vin);
  const double need = tc / vf::HERTZ_STEPS;
  if (dt > need * (1.0 + 1e-12) && hertz_error.empty())
    hertz_error = fmt::format(
        "Fix wall/mesh: bead {} hits wall {} at {:.4g} m/s{}: its Hertz contact lasts "
        "{:.3g} s, {:.3g} time steps of {:.3g} s; model hertz needs {} steps per contact: "
        "use timestep {:.3g} s or smaller (or model impulse)",
        (long) atom->tag[i], files[wall], vin, where, tc, tc / dt, dt, vf::HERTZ_STEPS, need);
  const double en = vf::restitution(vin, yield_velocity(i));
  if (en < damping->emin())
    error->one(FLERR,
               "Fix wall/mesh: bead {} at {:.4g} m/s against wall {}: e_n = {:.4g} is below the "
               "smallest restitution model hertz represents ({:.4g}): use model impulse",
               (long) atom->tag[i], vin, files[wall], en, damping->emin());
  const double top = damping->max_overlap(damping->alpha(en)) *
      vf::hertz_overlap_scale(m, vf::hertz_stiffness(estar, R), vin);
  if (top > (1.0 - core) * R && !warned_core) {
    warned_core = 1;
    // a core whose shell holds the overlap with 5 % to spare, else none fits
    const double fit = std::floor(100.0 * (1.0 - 1.05 * top / R)) / 100.0;
    const std::string cure = fit > 0.0
        ? fmt::format("core {:.2f} or smaller, or model impulse", fit)
        : std::string("model impulse");
    error->warning(FLERR,
                   "Fix wall/mesh: bead {} at {:.4g} m/s against wall {}: its Hertz overlap "
                   "would reach {:.3g} m, beyond the soft shell (1 - core) R = {:.3g} m; the hard "
                   "core takes over and the rebound is below e_n = {:.4g}: use {}",
                   (long) atom->tag[i], vin, files[wall], top, (1.0 - core) * R, en, cure);
  }
}

/* ----------------------------------------------------------------------
   hertz rod state: the slot of bead i's rod to bead tj (create = 1: a free slot if none)
------------------------------------------------------------------------- */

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
  error->one(FLERR, "Fix wall/mesh: bead {} handles more than {} rods in Hertz contact at once: "
                    "a fiber is an unbranched chain", (long) atom->tag[i], RSLOTS);
  return -1;
}

/* ----------------------------------------------------------------------
   hertz: a rod contact starts (or is carried into a run) at normal speed vin: as
   hertz_contact_start for a bead, with the contact point's mass m* and the rod radius
------------------------------------------------------------------------- */

void FixWallMesh::rod_contact_start(int i, double tj, double ms, double R, double vin, int wall,
                                    const char *where)
{
  const int slot = rod_slot(i, tj, 1);
  rodstate[i][slot * NRS + RVIMP] = vin;
  const double dt = update->dt;
  const double tc = vf::hertz_contact_time(ms, R, estar, vin);
  const double need = tc / vf::HERTZ_STEPS;
  if (dt > need * (1.0 + 1e-12) && hertz_error.empty())
    hertz_error = fmt::format(
        "Fix wall/mesh: the rod {}-{} hits wall {} at {:.4g} m/s{}: its Hertz contact lasts "
        "{:.3g} s, {:.3g} time steps of {:.3g} s; model hertz needs {} steps per contact: "
        "use timestep {:.3g} s or smaller (or model impulse)",
        (long) atom->tag[i], (long) tj, files[wall], vin, where, tc, tc / dt, dt,
        vf::HERTZ_STEPS, need);
  const double vy = vymode == VY_SPHERE ? vy_sphere
                                        : vf::yield_velocity_mass(mat.yield, estar, R, ms);
  const double en = vf::restitution(vin, vy);
  if (en < damping->emin())
    error->one(FLERR,
               "Fix wall/mesh: the rod {}-{} at {:.4g} m/s against wall {}: e_n = {:.4g} is below "
               "the smallest restitution model hertz represents ({:.4g}): use model impulse",
               (long) atom->tag[i], (long) tj, vin, files[wall], en, damping->emin());
}

/* ----------------------------------------------------------------------
   hertz rod-edge contact: the spring-dashpot of the beads (same e_n law) at the rod's nearest
   open or convex edge point inside the rod, with the contact point's m*, I* (vf::rod_impact)
   and the rod radius; force and spin torque shared (1 - u) : u by the two beads. All rods are
   evaluated from the same state (forces add), the ghost bead's share goes to its owner by
   reverse comm. Setup: as for beads, a rod whose beads have not moved since the last
   evaluation gets that force again.
------------------------------------------------------------------------- */

void FixWallMesh::rod_forces(int setup)
{
  grow_rod_buffers();
  double **x = atom->x, **v = atom->v, **omega = atom->omega;
  const double *radius = atom->radius, *rmass = atom->rmass;
  const tagint *tag = atom->tag;
  const int nlocal = atom->nlocal;
  const double dt = update->dt;
  const double step = (double) update->ntimestep;
  // post_integrate's legs are over; forward comm carries the ghosts' velocities and spins
  for (int i = 0; i < nlocal; i++) {
    legtau[i] = rodmoved[i] = 0.0;
    vf::copy3(x[i], xleg[i]);
  }
  vf_lammps::forward_comm(comm, this);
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
      if (atom->bond_type[i][m] <= 0) continue;
      const tagint tj = atom->bond_atom[i][m];
      if (!force->newton_bond && tag[i] > tj) continue;
      int j = atom->map(tj);
      if (j < 0)
        error->one(FLERR, "Fix wall/mesh: bead {} of the rod {}-{} is missing on this rank: "
                          "increase comm_modify cutoff beyond the longest rod",
                   (long) tj, (long) tag[i], (long) tj);
      j = domain->closest_image(i, j);
      if (!(atom->mask[j] & groupbit)) continue;
      int slot = rod_slot(i, (double) tj, 0);
      if (slot >= 0) seen[slot] = 1;
      const double R = std::min(radius[i], radius[j]);
      const double mi = rmass[i], mj = rmass[j];
      const double Ii = 0.4 * mi * radius[i] * radius[i], Ij = 0.4 * mj * radius[j] * radius[j];
      double lo[3], hi[3];
      for (int c = 0; c < 3; c++) {
        lo[c] = std::min(x[i][c], x[j][c]) - R;
        hi[c] = std::max(x[i][c], x[j][c]) + R;
      }
      index.query(lo, hi, cand);
      double dbest = R, ubest = 0.0, cbest[3] = {0, 0, 0};
      int kbest = -1;
      for (int t : cand) {
        const double *bx = &rodbox[6 * t];
        if (bx[0] > hi[0] || bx[3] < lo[0] || bx[1] > hi[1] || bx[4] < lo[1] || bx[2] > hi[2] ||
            bx[5] < lo[2])
          continue;
        for (int e = 0; e < 3; e++) {
          if (!rodedge[3 * t + e]) continue;
          const double *p = tri[t].v[e], *q = tri[t].v[(e + 1) % 3];
          double u, w;
          const double d = std::sqrt(vf::segment_segment(x[i], x[j], p, q, u, w));
          if (d >= dbest || u <= 1e-6 || u >= 1.0 - 1e-6) continue;
          dbest = d;
          ubest = u;
          for (int k = 0; k < 3; k++) cbest[k] = p[k] + w * (q[k] - p[k]);
          kbest = t;
        }
      }
      double *rs = slot >= 0 ? &rodstate[i][slot * NRS] : nullptr;
      if (setup && rs && rs[RVIMP] > 0.0 && kbest >= 0) {
        const double ms = 1.0 / vf::rod_inverse_mass(mi, mj, ubest);
        rod_contact_start(i, (double) tj, ms, R, rs[RVIMP], tri[kbest].wall,
                          " (a contact carried into this run)");
      }
      if (setup && rs && rs[RVIMP] > 0.0 && rs[RSTEP] == step && rs[RXI] == x[i][0] &&
          rs[RYI] == x[i][1] && rs[RZI] == x[i][2] && rs[RXJ] == x[j][0] &&
          rs[RYJ] == x[j][1] && rs[RZJ] == x[j][2]) {
        share(i, j, rs[RU], &rs[RFX], &rs[RTX]);
        continue;
      }
      if (kbest < 0) {    // no overlap: the contact (if any) is over
        if (rs) rs[RPART] = rs[RVIMP] = 0.0;
        continue;
      }
      const double u = ubest;
      double a[3], n[3];
      for (int k = 0; k < 3; k++) a[k] = (1.0 - u) * x[i][k] + u * x[j][k];
      vf::sub3(a, cbest, n);
      if (vf::normalize3(n) <= 0.0) continue;    // the axis on the edge: no direction
      const double delta = R - dbest;
      double vc[3], wc[3];
      for (int k = 0; k < 3; k++) {
        vc[k] = (1.0 - u) * v[i][k] + u * v[j][k];
        wc[k] = (1.0 - u) * omega[i][k] + u * omega[j][k];
      }
      const double vn = vf::dot3(vc, n);
      const double ms = 1.0 / vf::rod_inverse_mass(mi, mj, u);
      const double Is = 1.0 / vf::rod_inverse_mass(Ii, Ij, u);
      if (!rs || rs[RVIMP] == 0.0) {    // a new contact: its impact speed sets e_n
        rod_contact_start(i, (double) tj, ms, R, std::max(-vn, 1e-30), tri[kbest].wall, "");
        slot = rod_slot(i, (double) tj, 0);
        seen[slot] = 1;
        rs = &rodstate[i][slot * NRS];
        tally[4 * tri[kbest].wall] += 1.0;
        tally[4 * files.size()] += 1.0;
      }
      const double vy = vymode == VY_SPHERE ? vy_sphere
                                            : vf::yield_velocity_mass(mat.yield, estar, R, ms);
      const double en = vf::restitution(rs[RVIMP], vy);
      const double kn = vf::hertz_stiffness(estar, R);
      const double Fn = vf::hertz_normal_force(kn, ms, damping->alpha(en), delta, vn);
      double rc[3], ut[3], Ft[3];
      const double slip = vf::contact_slip(R, n, vc, wc, rc, ut);
      vf::coulomb_force(Fn, mat.friction, slip, ut, 1.0 / ms + R * R / Is, dt, Ft);
      double F[3], T[3];
      for (int k = 0; k < 3; k++) F[k] = Fn * n[k] + Ft[k];
      vf::cross3(rc, Ft, T);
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
        tally_impulse(tri[kbest].wall, J);
      }
    }
    for (int k = 0; k < RSLOTS; k++)
      if (!seen[k]) rodstate[i][k * NRS + RPART] = rodstate[i][k * NRS + RVIMP] = 0.0;
  }
  vf_lammps::reverse_comm(comm, this);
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
  // the walls' time (s) and travel (linear: |V| t in m; rotate: angle in rad; else 0)
  const int nt = (int) tally.size();
  if (n == nt) return wall_time;
  if (n == nt + 1)
    return motion.rotating() ? 2.0 * vf::PI * wall_time / motion.period()
                             : vf::len3(motion.velocity()) * wall_time;    // 0 if fixed
  MPI_Allreduce(tally.data(), tally_all.data(), (int) tally.size(), MPI_DOUBLE, MPI_SUM, world);
  return tally_all[n];
}

/* ----------------------------------------------------------------------
   global restart state: number of walls, number of triangles, then the summed tallies
------------------------------------------------------------------------- */

void FixWallMesh::write_restart(FILE *fp)
{
  MPI_Allreduce(tally.data(), tally_all.data(), (int) tally.size(), MPI_DOUBLE, MPI_SUM, world);
  // -(number of walls) marks the layout with the rod impacts after the per-wall tallies,
  // -(number of triangles) - 1 the one with the wall's time after them
  std::vector<double> list{-(double) files.size(), -(double) tri.size() - 1.0};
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
  const int rodcount = head[0] < 0.0;    // written with the rod impact count
  const int nwall = (int) std::fabs(head[0]);
  const int timed = head[1] < 0.0;    // written with the wall's time
  const bigint ntri = timed ? (bigint) (-head[1] - 1.0) : (bigint) head[1];
  if (nwall != (int) files.size())
    error->all(FLERR, "Fix wall/mesh {}: the restart file holds the tallies of {} walls, the fix "
                      "has {}: give the same STL files in the same order", id, nwall,
               files.size());
  if (ntri != (bigint) tri.size() && comm->me == 0)
    error->warning(FLERR, "Fix wall/mesh {}: the walls had {} triangles when the restart file "
                          "was written, now {}", id, ntri, tri.size());
  // the whole sum goes to rank 0: compute_scalar/vector add up the ranks' tallies
  std::fill(tally.begin(), tally.end(), 0.0);
  if (comm->me == 0)
    memcpy(tally.data(), buf + sizeof(head),
           (rodcount ? tally.size() : tally.size() - 1) * sizeof(double));
  // the wall continues its motion from where it was (files without it: from its start pose)
  wall_time = 0.0;
  if (timed) memcpy(&wall_time, buf + sizeof(head) + tally.size() * sizeof(double), sizeof(double));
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
  ccount[i] = -1;
  for (int k = 0; k < RCSLOTS; k++) rodclear[i][k * NRC + RCTAG] = 0.0;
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
      (double) tri.size() * sizeof(vf::Triangle) + (double) nmax_f * NFS * sizeof(double);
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
  double **x = atom->x, **v = atom->v, **omega = atom->omega;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const double dt = update->dt;
  const double *V = motion.velocity();
  grow_frame();
  if (!motion.rotating()) {
    for (int i = 0; i < nlocal; i++) {
      if (!(mask[i] & groupbit)) continue;
      motion.to_body(t1, x[i], x[i]);
      for (int k = 0; k < 3; k++) v[i][k] -= V[k];
    }
    return;
  }
  step_t0 = t0;
  motion.rotation(0.5 * (t0 + t1), frame_R);
  double W[3];
  motion.angular_velocity(W);
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    double *fs = fsave[i];
    double p0[3], b0[3], b1[3], w[3];
    vf::copy3(v[i], &fs[SVX]);
    vf::copy3(omega[i], &fs[SWX]);
    for (int k = 0; k < 3; k++) p0[k] = x[i][k] - dt * v[i][k];
    motion.to_body(t0, p0, b0);
    motion.to_body(t1, x[i], b1);
    vf::copy3(b1, x[i]);
    for (int k = 0; k < 3; k++) v[i][k] = (b1[k] - b0[k]) / dt;
    vf::sub3(omega[i], W, w);
    vf::unrotate_vector(frame_R, w, omega[i]);
    vf::copy3(v[i], &fs[SBVX]);
    vf::copy3(omega[i], &fs[SBWX]);
  }
}

void FixWallMesh::step_to_world(double t1)
{
  double **x = atom->x, **v = atom->v, **omega = atom->omega;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const double *V = motion.velocity();
  if (!motion.rotating()) {
    for (int i = 0; i < nlocal; i++) {
      if (!(mask[i] & groupbit)) continue;
      motion.to_world(t1, x[i], x[i]);
      for (int k = 0; k < 3; k++) v[i][k] += V[k];
    }
    return;
  }
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double *fs = fsave[i];
    double d[3], dw[3];
    motion.to_world(t1, x[i], x[i]);
    vf::sub3(v[i], &fs[SBVX], d);
    vf::rotate_vector(frame_R, d, dw);
    vf::add3(&fs[SVX], dw, v[i]);
    vf::sub3(omega[i], &fs[SBWX], d);
    vf::rotate_vector(frame_R, d, dw);
    vf::add3(&fs[SWX], dw, omega[i]);
  }
  motion.rotation(0.0, frame_R);
}

/* ----------------------------------------------------------------------
   a bead impact on a turning wall at time tc, body position pc: the bead's velocity and spin
   become its world ones (those of the step with the changes so far) relative to the wall's
   at the touch, in the body frame (vin, win; the step's chord values are kept in vkeep, wkeep);
   touch_done then puts the impact's change on the chord for the rest of the step and, turned
   with the pose at tc, on the world velocity and spin (fsave), which step_to_world returns
------------------------------------------------------------------------- */

void FixWallMesh::touch_velocity(int i, double tc, const double pc[3], double Rc[3][3],
                                 double vkeep[3], double wkeep[3], double vin[3], double win[3])
{
  double *fs = fsave[i];
  double d[3], vw[3], ww[3], xw[3], vs[3], W[3];
  vf::copy3(atom->v[i], vkeep);
  vf::copy3(atom->omega[i], wkeep);
  vf::sub3(vkeep, &fs[SBVX], d);
  vf::rotate_vector(frame_R, d, vw);
  vf::add3(&fs[SVX], vw, vw);
  vf::sub3(wkeep, &fs[SBWX], d);
  vf::rotate_vector(frame_R, d, ww);
  vf::add3(&fs[SWX], ww, ww);
  motion.rotation(tc, Rc);
  motion.to_world(tc, pc, xw);
  motion.surface_velocity(xw, vs);
  motion.angular_velocity(W);
  vf::sub3(vw, vs, d);
  vf::unrotate_vector(Rc, d, vin);
  vf::sub3(ww, W, d);
  vf::unrotate_vector(Rc, d, win);
  vf::copy3(vin, atom->v[i]);
  vf::copy3(win, atom->omega[i]);
}

void FixWallMesh::touch_done(int i, const double Rc[3][3], const double vkeep[3],
                             const double wkeep[3], const double vin[3], const double win[3])
{
  double *fs = fsave[i];
  double dv[3], dw[3], g[3];
  vf::sub3(atom->v[i], vin, dv);
  vf::sub3(atom->omega[i], win, dw);
  vf::add3(vkeep, dv, atom->v[i]);
  vf::add3(wkeep, dw, atom->omega[i]);
  vf::add3(&fs[SBVX], dv, &fs[SBVX]);
  vf::add3(&fs[SBWX], dw, &fs[SBWX]);
  vf::rotate_vector(Rc, dv, g);
  vf::add3(&fs[SVX], g, &fs[SVX]);
  vf::rotate_vector(Rc, dw, g);
  vf::add3(&fs[SWX], g, &fs[SWX]);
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
  double **x = atom->x, **v = atom->v, **omega = atom->omega;
  double **f = atom->f, **torque = atom->torque;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  grow_frame();
  motion.rotation(t, frame_R);
  double W[3];
  motion.angular_velocity(W);
  for (int i = 0; i < nall; i++) {
    if (!(mask[i] & groupbit)) continue;
    double *fs = fsave[i];
    vf::copy3(x[i], &fs[SX]);
    vf::copy3(v[i], &fs[SVX]);
    vf::copy3(omega[i], &fs[SWX]);
    double vs[3], r[3];
    motion.surface_velocity(x[i], vs);
    motion.to_body(t, x[i], x[i]);
    vf::sub3(v[i], vs, r);
    if (!motion.rotating()) {
      vf::copy3(r, v[i]);
      continue;
    }
    vf::unrotate_vector(frame_R, r, v[i]);
    vf::sub3(omega[i], W, r);
    vf::unrotate_vector(frame_R, r, omega[i]);
    if (i < nlocal) {
      vf::unrotate_vector(frame_R, f[i], f[i]);
      vf::unrotate_vector(frame_R, torque[i], torque[i]);
    }
  }
}

void FixWallMesh::instant_to_world()
{
  double **x = atom->x, **v = atom->v, **omega = atom->omega;
  double **f = atom->f, **torque = atom->torque;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  for (int i = 0; i < nall; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double *fs = fsave[i];
    vf::copy3(&fs[SX], x[i]);
    vf::copy3(&fs[SVX], v[i]);
    vf::copy3(&fs[SWX], omega[i]);
    if (motion.rotating() && i < nlocal) {
      vf::rotate_vector(frame_R, f[i], f[i]);
      vf::rotate_vector(frame_R, torque[i], torque[i]);
    }
  }
  motion.rotation(0.0, frame_R);
}

/* ----------------------------------------------------------------------
   impulse J on a bead (body frame) given to wall w: the wall gets -J in the world frame
------------------------------------------------------------------------- */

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
