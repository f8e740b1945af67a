// fix wall/mesh's passes over its beads (wall_pass.h; docs/fix_wall_mesh.md)
#include "wall_pass.h"

#include "vec3.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace vf {

void WallPass::begin_run(double rmax)
{
  walls.skin = 2.0 * rmax;
  for (int i = 0; i < atoms.nlocal; i++) clear_bead_caches(atoms.ccount[i], atoms.rodclear[i]);
}

/* swept-sphere contact over the step (seed eq. 33-40 at each impact) */

void WallPass::sweep_beads()
{
  double **x = atoms.a.x, **v = atoms.a.v;
  const int nlocal = atoms.nlocal;
  if (rods)
    for (int i = 0; i < nlocal; i++) atoms.rodmoved[i] = 0.0;
  for (int i = 0; i < nlocal; i++) {
    if (!(atoms.mask[i] & atoms.groupbit)) continue;
    double p0[3], d[3];
    scale3(dt, v[i], d);
    sub3(x[i], d, p0);    // start of the step: nve/sphere moved the bead by dt v
    // fast path: the nearest triangle of the bead's list is out of reach of the whole step
    if (walls.step_is_free(atoms.bead_cache(i), p0, x[i], d, atoms.a.radius[i])) {
      add3(p0, d, x[i]);    // as the sweep: the end of the free step from p0
      atoms.travel[i] += std::sqrt(dot3(d, d));
      if (rods) {
        copy3(p0, atoms.a.xleg[i]);
        atoms.a.legtau[i] = 1.0;
      }
      continue;
    }
    sweep_bead(i, p0, 1.0);
  }
}

void WallPass::sweep_bead(int i, double p0[3], double tau)
{
  // per impact: the counts, the hertz contact bookkeeping and the tallied impulse
  const ContactBead cb = atoms.bead(i);
  BeadImpacts hooks(contacts, walls, cb, dt, pose(), report);
  const double R = atoms.a.radius[i], m = atoms.a.rmass[i];
  SweepBead b{atoms.a.x[i],  atoms.a.v[i], atoms.a.omega[i], R, m, &atoms.travel[i],
              contacts.yield_velocity(R, m), motion.rotating() ? atoms.fsave[i] : nullptr};
  const WallStep turn = turning_step(motion, t0, frame);
  BeadCache bc = atoms.bead_cache(i);
  tau = walls.sweep(b, bc, p0, tau, dt, motion.rotating() ? &turn : nullptr, hooks);
  if (rods) {
    copy3(p0, atoms.a.xleg[i]);
    atoms.a.legtau[i] = tau;
  }
}

/* rod-wall contact: a capsule of radius min(R_i, R_j) (hertz: times core) per rod against the
   triangle edges, swept over the beads' last straight legs; the rod impact (vf::rod_impact)
   changes both beads, which go back to their poses at the touch and travel the rest of their
   legs (swept again as beads). The rank that owns the bead storing the bond handles the rod;
   the rods are done in two colours (the parity of the lower bead ID), each colour's changes
   summed on the beads' owners (reverse comm) before the next, and the two colours twice. */

void WallPass::rod_passes(WallEngine &e, const std::vector<HandledRod> &list)
{
  const int nlocal = atoms.nlocal;

  double **dbuf = atoms.a.change;
  int nmoved = 0;        // beads changed by rod impacts in the first round, on this rank
  bool stale = false;    // a pass changed beads: their ghosts are to be refreshed
  for (int pass = 0; pass < 4; pass++) {
    // no rod impact anywhere in the first round: the second would find none either
    if (pass == 2 && e.max_all(nmoved) == 0) break;
    if (stale) e.forward();    // else the ghosts are current from above
    if (atoms.nall > 0) memset(&dbuf[0][0], 0, sizeof(double) * ROD_CHANGE_ROW * atoms.nall);
    // second round: only rods a first-round impact changed (the others would repeat it); in
    // pass 0 no bead has changed since the list: a near rod's rod_far stays false
    int touched = 0;
    for (const auto &rod : list)
      if (rod_in_pass(rod, pass, atoms.rodmoved)) touched |= rod_one(rod, pass > 0 || !rod.near);
    // no rod touched on any rank: no change to sum and none to pass on (one reduction instead
    // of the reverse and the next forward communication)
    stale = e.max_all(touched) != 0;
    if (!stale) continue;
    e.reverse();
    for (int i = 0; i < nlocal; i++) {
      double p0[3], tau;
      if (!rod_changes(dbuf[i], atoms.a.xleg[i], atoms.a.v[i], atoms.a.omega[i], p0, tau))
        continue;
      nmoved++;    // a rod touched it: the rest of its leg with the new velocity
      atoms.rodmoved[i] = 1.0;
      sweep_bead(i, p0, tau);
    }
  }
}

// the rod from bead i (owned) to bead j (owned or ghost): its first approaching touch, the
// impact into the changes; far: whether rod_far is to be asked (else known to be false)
bool WallPass::rod_one(const HandledRod &rod, bool far)
{
  const int i = rod.i, j = rod.j;
  if (far && rod_far(i, rod.m, j, contacts.rod_radius(atoms.a.radius[i], atoms.a.radius[j])))
    return false;
  return contacts.rod_touch(walls, atoms.bead(i), atoms.bead(j), atoms.rodstate[i], dt, pose(),
                            report);
}

void WallPass::beads_step_to_body(double t0, double t1)
{
  const BeadArrays &b = atoms.a;
  for (int i = 0; i < atoms.nlocal; i++)
    if (atoms.mask[i] & atoms.groupbit)
      step_to_body(motion, frame, t0, t1, dt, b.x[i], b.v[i], b.omega[i], atoms.fsave[i]);
}

void WallPass::beads_step_to_world(double t1)
{
  const BeadArrays &b = atoms.a;
  for (int i = 0; i < atoms.nlocal; i++)
    if (atoms.mask[i] & atoms.groupbit)
      step_to_world(motion, frame, t1, b.x[i], b.v[i], b.omega[i], atoms.fsave[i]);
}

void WallPass::beads_instant_to_body(double t)
{
  const BeadArrays &b = atoms.a;
  for (int i = 0; i < atoms.nall; i++)
    if (atoms.mask[i] & atoms.groupbit)
      instant_to_body(motion, frame, t, b.x[i], b.v[i], b.omega[i],
                      i < atoms.nlocal ? b.f[i] : nullptr,
                      i < atoms.nlocal ? b.torque[i] : nullptr, atoms.fsave[i]);
}

void WallPass::beads_instant_to_world()
{
  const BeadArrays &b = atoms.a;
  for (int i = 0; i < atoms.nall; i++)
    if (atoms.mask[i] & atoms.groupbit)
      instant_to_world(motion, frame, b.x[i], b.v[i], b.omega[i],
                       i < atoms.nlocal ? b.f[i] : nullptr,
                       i < atoms.nlocal ? b.torque[i] : nullptr, atoms.fsave[i]);
}

/* hertz: the spring-dashpot on the nearest feature, same e_n as the impulse model
   (WallContacts::bead_force, rod_force). At a run's setup no time passes. Rods: all are
   evaluated from the same state (forces add), the ghost bead's share goes to its owner by
   reverse comm. */

void WallPass::bead_forces(bool setup, double step)
{
  for (int i = 0; i < atoms.nlocal; i++)
    if (atoms.mask[i] & atoms.groupbit)
      contacts.bead_force(walls, atoms.bead(i), setup, step, dt, pose(), report);
}

void WallPass::rod_forces(WallEngine &e, bool setup, double step)
{
  const int nlocal = atoms.nlocal;
  double **x = atoms.a.x, **dbuf = atoms.a.change;
  // post_integrate's legs are over; forward comm carries the ghosts' velocities and spins
  for (int i = 0; i < nlocal; i++) {
    atoms.a.legtau[i] = atoms.rodmoved[i] = 0.0;
    copy3(x[i], atoms.a.xleg[i]);
  }
  e.forward();
  if (atoms.nall > 0) memset(&dbuf[0][0], 0, sizeof(double) * ROD_CHANGE_ROW * atoms.nall);
  for (int i = 0; i < nlocal; i++) {
    if (!(atoms.mask[i] & atoms.groupbit)) continue;
    int seen[ROD_SLOTS] = {0, 0};
    for (int m = 0; m < atoms.num_bond[i]; m++) {
      const int j = e.partner(i, m);
      if (j >= 0)
        contacts.rod_force(walls, atoms.bead(i), atoms.bead(j), atoms.rodstate[i], seen, setup,
                           step, dt, pose(), report);
    }
    rod_slots_end(atoms.rodstate[i], seen);
  }
  e.reverse();
  for (int i = 0; i < nlocal; i++) {
    add3(atoms.a.f[i], &dbuf[i][DPX], atoms.a.f[i]);
    add3(atoms.a.torque[i], &dbuf[i][DVX], atoms.a.torque[i]);
  }
}

/* start checks */

StartBad WallPass::bead_start_scan(double rmax) const
{
  StartBad bad;
  double **x = atoms.a.x;
  for (int i = 0; i < atoms.nlocal; i++) {
    if (!(atoms.mask[i] & atoms.groupbit)) continue;
    if (atoms.a.vimpact[i] > 0.0) continue;    // in a hertz contact (a later run, or a restart)
    const double R = atoms.a.radius[i];
    double d;
    int k;
    const int kind = walls.start_state(x[i], R, rmax, d, k);
    if (kind && (double) atoms.tag[i] < bad.tag) {
      bad.tag = (double) atoms.tag[i];
      bad.info[0] = x[i][0];
      bad.info[1] = x[i][1];
      bad.info[2] = x[i][2];
      bad.info[3] = d;
      bad.info[4] = R;
      bad.info[5] = kind + 10.0 * walls.triangles()[k].wall;
    }
  }
  return bad;
}

std::string bead_start_message(const WallContacts &c, double tag, const double info[6])
{
  const int kind = (int) std::lround(info[5]) % 10, wall = (int) std::lround(info[5]) / 10;
  return bead_start_error(kind, (long long) tag, info, c.files[wall], info[3], info[4]);
}

std::string rod_start_message(const WallContacts &c, double tag, const double info[4])
{
  return rod_start_error((long long) tag, std::lround(info[0]),
                         c.files[(int) std::lround(info[3])], info[1], info[2]);
}

}    // namespace vf
