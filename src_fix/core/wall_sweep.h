// The engine-neutral part of fix wall/mesh (docs/fix_wall_mesh.md): the walls' triangles with
// their grid index and rod edges, the per-bead triangle candidate cache, the swept bead with its
// impacts (the first touch along the step's path, the impact law, the rest of the path), the
// rods' edge searches, the Hertz wall force and, for moving walls, the per-bead frame changes.
// The engine adapters (src_fix/lammps, src_fix/liggghts) keep the per-atom storage, the MPI
// communication, the tallies and the messages, and call this once per bead.
// Engine-neutral: no LAMMPS header; plain arrays.
#ifndef VF_WALL_SWEEP_H
#define VF_WALL_SWEEP_H

#include "impact.h"
#include "trimesh.h"
#include "vec3.h"
#include "wall_motion.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace vf {

// One bead's search cache (rows owned by the adapter, moved with the atom): the triangles within
// radius + skin of the reference position ref, nearest first, and their distances from it;
// count -1 = none yet, -2 = too many (full grid search until the bead has moved the skin).
struct BeadCache {
  static constexpr int KMAX = 24;    // triangles per list
  int *count;
  int *list;       // KMAX
  double *dist;    // KMAX
  double *ref;     // 3
};

// One bead in the wall's body frame, changed in place by a sweep.
struct SweepBead {
  double *x, *v, *omega;
  double radius, mass;
  double *travel;    // path length swept so far (an upper bound of the path)
  double vy;         // yield velocity of its impacts
  double *frame;     // turning walls: its FrameRow (else unused)
};

// Per bead in a turning wall's step: world position, velocity and spin, and the body-frame
// velocity and spin of the step (the chord), in this order.
enum FrameRow { FSX, FSY, FSZ, FSVX, FSVY, FSVZ, FSWX, FSWY, FSWZ, FSBVX, FSBVY, FSBVZ,
                FSBWX, FSBWY, FSBWZ, FRAME_ROW };

// A step of a turning wall from time t0; R: the body frame's pose at the step's middle.
struct WallStep {
  const WallMotion *motion = nullptr;
  double t0 = 0.0;
  double R[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
};

// The adapter's bookkeeping of the bead impacts of a sweep.
class ImpactHooks {
 public:
  virtual ~ImpactHooks() = default;
  // a bead touches triangle t (of wall triangles()[t].wall) at normal speed vn, before the
  // impact law acts
  virtual void touch(int t, double vn) = 0;
  // the impulse J given to the bead at that touch (body frame; R: the pose of J's frame,
  // nullptr: the step's)
  virtual void impulse(int t, const double J[3], const double (*R)[3]) = 0;
};

// The first approaching touch of a swept rod with a rod edge (WallSweep::rod_first_touch).
struct RodTouch {
  double s = 2.0, u = 0.0, n[3] = {0, 0, 0};
  int tri = -1;
};

class WallSweep {
 public:
  static constexpr int MAXBOUNCE = 32;    // impacts of one bead within one step before it stops

  // the walls' triangles (of every wall); finds the rod edges, their boxes, the mesh's extent
  void set_mesh(std::vector<Triangle> tri);
  const std::vector<Triangle> &triangles() const { return tri_; }
  // bins of about the mean triangle edge, no smaller than the largest bead diameter 2 rmax
  void build_index(double rmax);
  const MeshIndex &index() const { return index_; }

  // model settings: rfac scales the bead radius for the sweep (1: impulse; hertz: the hard-core
  // fraction), the material's friction acts at impacts, skin and cache as fix keywords
  double rfac = 1.0;
  double friction = 0.3;
  double skin = 0.0;
  bool usecache = true;

  // nearest triangle within range of p: its distance (or -1), index k, point c and feature
  double nearest(const double p[3], double range, int &k, double c[3], int &feature);
  // a bead at p of radius R overlapping a wall: true, with the unit normal n from the nearest
  // triangle k to the bead (that triangle's normal if the centre is on it) and the overlap
  bool bead_contact(const double p[3], double R, double n[3], double &delta, int &k);
  // a bead at p of radius R before the run: 0 = clear, 1 = overlapping a triangle, 2 = behind
  // the triangles (their normals point into the fluid); d: distance to the nearest (-1: none
  // within the mesh's extent), k: it
  int start_state(const double p[3], double R, double rmax, double &d, int &k);
  // a rod from a to b of radius R starting across a rod edge (closer than 0.99 R at a point
  // inside the rod): true, with the distance d and the triangle k
  bool rod_starts_across(const double a[3], const double b[3], double R, double &d, int &k);

  // the step p0 -> x cannot touch a triangle (the nearest of the list is out of reach): true
  // (inline: called for every bead at every step)
  bool step_is_free(const BeadCache &c, const double p0[3], const double x[3],
                    const double d[3], double radius) const;

  // Bead b from p0 over the fraction tau of the step dt with its velocity, with impacts on the
  // way (first touch, impact law, the rest of the path with the new velocity). Sets b.x; p0
  // becomes the start of the last straight leg, whose fraction is returned. turning: the step
  // of a turning wall (the impact acts on the velocity relative to the wall at the touch).
  double sweep(SweepBead &b, BeadCache &c, double p0[3], double tau, double dt,
               const WallStep *turning, ImpactHooks &hooks);

  // Rods. Whether the rod from bead i to bead j (legs a0 -> a1, b0 -> b1 of this step; travel:
  // both beads' path lengths; tag: bead j's ID) can reach no rod edge in this step, with the
  // cached clearance row rc (RodClear; rebuilt when the beads have moved the skin).
  enum RodClear { RCX, RCY, RCZ, RCLEAR, RHALF, RCTAG, RTI, RTJ, ROD_CLEAR };
  // (inline: asked for every rod at every step; the row's rebuild is rod_far_rebuild)
  bool rod_far(double *rc, const double a0[3], const double a1[3], const double b0[3],
               const double b1[3], double travel_i, double travel_j, double tag, double R);
  // the rod's axis swept over the legs a0 -> a1, b0 -> b1: its first touch with a rod edge at
  // a point inside the rod, approaching the wall with the axis velocity of va, vb
  bool rod_first_touch(const double a0[3], const double a1[3], const double b0[3],
                       const double b1[3], const double va[3], const double vb[3], double R,
                       RodTouch &touch);
  // the nearest rod edge point c within R of the rod a-b at a point u inside the rod: its
  // distance (R if none), the triangle k (-1 if none)
  double rod_nearest_edge(const double a[3], const double b[3], double R, double &u, double c[3],
                          int &k);

 private:
  std::vector<Triangle> tri_;
  std::vector<char> rodedge_;    // per triangle edge: rods test it (open or convex, once)
  std::vector<double> rodbox_;   // per triangle with a rod edge: its box (lo, hi); else empty
  MeshIndex index_;
  double diag_ = 0.0;            // the diagonal of the mesh's bounding box
  std::vector<int> cand_;        // the candidate triangles of the last query
  bool outside_box(int t, const double lo[3], const double hi[3]) const;
  // rod_far with the clearance row rc rebuilt around the legs (v2: the larger leg, squared)
  bool rod_far_rebuild(double *rc, const double a0[3], const double a1[3], const double b0[3],
                       const double b1[3], double travel_i, double travel_j, double tag,
                       double R, double v2);
  // the triangles (into cand_) the sphere of radius R swept from p0 over d can touch; radius:
  // the bead's own radius (the list's reach)
  void candidates(BeadCache &c, const double p0[3], const double d[3], double R, double radius);
};

// A rod (beads i, j) in contact at rod coordinate u with the edge point c at distance d: the
// unit normal n from c to the axis, the overlap R - d, the contact point's velocity v and spin w
// ((1 - u) : u of the beads') and its mass m* and inertia I* (see rod_impact). False if the axis
// lies on the edge (no normal).
struct RodPoint {
  double n[3], delta, v[3], w[3], m, I;
};
bool rod_point(const double xi[3], const double xj[3], const double vi[3], const double vj[3],
               const double wi[3], const double wj[3], double mi, double mj, double Ii, double Ij,
               double u, const double c[3], double d, double R, RodPoint &p);

// Hertz spring-dashpot with Coulomb friction of a sphere (or a rod's contact point: mass m,
// inertia I) of radius R on a wall of unit normal n at overlap delta, moving with v and
// spinning with w; e_n from the contact's impact speed vimpact. Adds the force into F and the
// torque into T (as the bead-rod kernels of beadrod.h, never zeroes them).
void hertz_wall_force(const HertzDamping &damping, double estar, double friction, double R,
                      double m, double I, const double n[3], double delta, const double v[3],
                      const double w[3], double vimpact, double vy, double dt, double F[3],
                      double T[3]);

// A Hertz contact starting at normal speed vin: its duration, whether the step resolves it,
// e_n and whether the model represents it, and the largest overlap (against the soft shell
// (1 - core) R; fit: the largest core that holds it with 5 % to spare, <= 0 if none).
struct HertzStart {
  double tc, need, en, top, fit;
  bool coarse, below_emin, beyond_core;
};
HertzStart hertz_start(const HertzDamping &damping, double estar, double m, double R, double vin,
                       double vy, double core, double dt);

// Moving walls: the bead's step x - dt v -> x from the world into the body frame of the step
// (t0, t1) and back; a translation moves x and v only, a rotation records the bead in its
// frame row. Instant: at time t, positions, velocities and spins (and forces, torques) of a
// bead into the pose at t (fs: its frame row; f, tq may be nullptr) and back.
void step_to_body(const WallMotion &m, const double R[3][3], double t0, double t1, double dt,
                  double x[3], double v[3], double w[3], double *fs);
void step_to_world(const WallMotion &m, const double R[3][3], double t1, double x[3], double v[3],
                   double w[3], const double *fs);
void instant_to_body(const WallMotion &m, const double R[3][3], double t, double x[3],
                     double v[3], double w[3], double *f, double *tq, double *fs);
void instant_to_world(const WallMotion &m, const double R[3][3], double x[3], double v[3],
                      double w[3], double *f, double *tq, const double *fs);

inline bool WallSweep::step_is_free(const BeadCache &bc, const double p0[3], const double x[3],
                                    const double d[3], double radius) const
{
  const int count = *bc.count;
  if (count < 0) return false;
  double a[3], b[3];
  sub3(p0, bc.ref, a);
  sub3(x, bc.ref, b);
  const double r2 = std::max(dot3(a, a), dot3(b, b));
  const double reach = (radius * rfac + std::sqrt(r2)) * (1.0 + 1e-9);
  return r2 <= skin * skin && dot3(d, d) <= skin * skin && (count == 0 || bc.dist[0] > reach);
}

/* The rod's axis stays in the hull of its beads' legs, so within h (the largest distance of the
   four leg ends from the rod's reference point c) of c; the cached clearance is a lower bound
   of the distance from c to every rod edge. The margin keeps every case in which
   sweep_capsule_edge could report a touch (gap below its tolerance, or 200 advances of less
   than 1/150 of the step) on the full test, so skipping changes no result. */
inline bool WallSweep::rod_far(double *rc, const double a0[3], const double a1[3],
                               const double b0[3], const double b1[3], double travel_i,
                               double travel_j, double tag, double R)
{
  double da[3], db[3];
  sub3(a1, a0, da);
  sub3(b1, b0, db);
  const double v2 = std::max(dot3(da, da), dot3(db, db));    // largest leg, squared
  if (rc[RCTAG] == tag) {
    // no point of either bead's path has moved farther from c than its path length since the
    // reference (travel), so the axis stays within RHALF + grow of c
    const double grow = std::max(travel_i - rc[RTI], travel_j - rc[RTJ]);
    if (grow >= 0.0) {
      // far: the gap left, clear - RHALF - grow - R, exceeds both margins (without a sqrt)
      const double slack = rc[RCLEAR] * (1.0 - 1e-9) - rc[RHALF] - grow - R;
      if (slack > 2e-6 * R && v2 < 22500.0 * slack * slack) return true;
      if (grow <= skin) return false;    // near an edge, not moved enough to rebuild
    }
  }
  return rod_far_rebuild(rc, a0, a1, b0, b1, travel_i, travel_j, tag, R, v2);
}

}    // namespace vf

#endif
