// Bead-wall impact model of the seed (section 2.2, eq. 33-40) with the restitution law of
// docs/fix_wall_mesh.md: elastic-perfectly-plastic sphere on a plane (Thornton 1997).
// Engine-neutral: no LAMMPS header.
#ifndef VF_IMPACT_H
#define VF_IMPACT_H

#include "registry.h"

#include <vector>

namespace vf {

// Wall contact models of fix wall/mesh (keyword model). The two are integrated differently
// (an instantaneous impulse after the step; a force within it, with contact state per bead),
// so an entry names which of the fix's two code paths it takes: a model of a new kind needs
// that path in the fix besides its line here (docs/extending.md).
enum class WallContact { IMPULSE, HERTZ };
struct WallModel {
  const char *name;
  const char *description;
  WallContact contact;
};
// impulse, hertz
const Registry<WallModel> &wall_models();

struct ImpactMaterial {
  double E_wall = 320e9, nu_wall = 0.22;                      // seed Table 1, nozzle
  double E_bead = 8e9, nu_bead = 0.0, yield = 0.5e9, rho = 1540.0;    // seed Table 1, fiber
  double friction = 0.3;    // Coulomb sliding friction f_p (the seed gives no value)
};

// E* = [(1 - nu_s^2)/E_s + (1 - nu_p^2)/E_p]^-1  (seed eq. 37)
double equivalent_modulus(const ImpactMaterial &m);
// V_y = 1.56 sqrt(sigma_y^5 / (E*^4 rho_p)): a solid sphere of the particle's density
double yield_velocity_sphere(double yield, double Estar, double rho);
// V_y^2 = pi^5 R^3 sigma_y^5 / (30 E*^4 m): the bead's real mass m (a rod segment's)
double yield_velocity_mass(double yield, double Estar, double R, double mass);
// normal restitution: 1 for vn <= vy, Thornton's law of r = vy/vn above (replaces seed eq. 36)
double restitution(double vn, double vy);

// Slip of the contact point of a sphere (radius R, velocity v, angular velocity w) touching a
// wall of unit normal n: rc = -R n is the contact point from the centre, u_t the tangential part
// of v + w x rc. Returns |u_t|.
double contact_slip(double R, const double n[3], const double v[3], const double w[3],
                    double rc[3], double ut[3]);

struct ImpactResult {
  double J[3];     // impulse given to the bead (the wall gets -J)
  int sliding;     // 1 = sliding (Coulomb), 0 = sticking (rolling without slip)
};

// Instantaneous impact of a sphere (mass m, radius R, inertia I) with a wall of unit normal n
// (from the wall to the bead centre). v and w (angular velocity) are updated in place.
// Normal: v_n' = -e_n v_n (eq. 33). Tangential: the slip of the contact point
// u_t = v_t + w x (-R n) is removed when the needed impulse is within the friction cone
// (sticking, eq. 38-39: |u_t| <= (1 + m R^2 / I) f (1 + e_n) |v_n|, i.e. the critical angle of
// eq. 40 with 7/2 for a solid sphere), else the impulse is f J_n against the slip (sliding,
// eq. 34-35). Spin changes by (-R n) x J_t / I.
// impact and rod_impact are state updates (v, w changed in place), not loads added to outputs.
ImpactResult impact(double m, double R, double I, const double n[3], double v[3], double w[3],
                    double en, double friction);

// Rod (capsule) impact at rod coordinate u in [0,1] of the rod from bead i (u = 0) to bead j
// (u = 1), two point masses mi, mj with spins wi, wj (inertia Ii, Ij), capsule radius R, wall
// normal n at the contact. The contact point moves with the axis point (1-u) v_i + u v_j and
// spins with (1-u) w_i + u w_j; the wall's impulse J acts there and is shared linearly,
// (1-u) J to bead i and u J to bead j (and the spin impulse (-R n) x J_t likewise): linear
// momentum is J, and the angular momentum about the contact point is unchanged, as for the
// wall's impulse itself. Seen from the contact point the two beads are one sphere of mass
// 1/m* = (1-u)^2/mi + u^2/mj and inertia 1/I* = (1-u)^2/Ii + u^2/Ij, so the sphere law
// impact() above gives J (e_n, sticking or sliding). v and w of both beads are updated in place.
ImpactResult rod_impact(double mi, double mj, double Ii, double Ij, double u, double R,
                        const double n[3], double vi[3], double vj[3], double wi[3], double wj[3],
                        double en, double friction);
// 1/m* of the rod's contact point (see rod_impact)
inline double rod_inverse_mass(double mi, double mj, double u)
{
  return (1.0 - u) * (1.0 - u) / mi + u * u / mj;
}

// Soft Hertz spring-dashpot with the same restitution (model hertz):
// F_n = max(0, k d^1.5 + alpha(e) sqrt(m k) d^0.25 (-d')), k = 4/3 E* sqrt(R); the clamp at
// zero keeps the dashpot from pulling the bead back near separation. alpha(e) makes the
// dimensionless contact x'' = -max(0, x^1.5 + alpha x^0.25 x') rebound with e exactly (the
// overlap in units of (m V^2 / k)^(2/5), the time in (m/k)^(2/5) V^(-1/5)); a table of e(alpha)
// and of the largest overlap is built once and inverted.
double hertz_stiffness(double Estar, double R);
double hertz_normal_force(double k, double m, double alpha, double delta, double vn);
// overlap scale (m V^2 / k)^(2/5) of an impact at normal speed V
double hertz_overlap_scale(double m, double k, double V);
// duration of an elastic Hertz impact, 2.87 (m^2 / (R E*^2 V))^(1/5) (Johnson 1985, sec. 11.4)
double hertz_contact_time(double m, double R, double Estar, double V);
// model hertz needs dt <= t_c / HERTZ_STEPS: rebound within 0.7 % of e_n at 20 m/s, 1.6 % at
// 80 m/s (measured, docs/fix_wall_mesh.md)
constexpr int HERTZ_STEPS = 20;

// Coulomb friction against the slip u_t (|u_t| = slip) of the contact point: magnitude
// f F_n (F_n >= 0, the clamped normal force), capped at slip / (k_t dt) so that one step stops
// the slip instead of reversing it (k_t = 1/m + R^2/I). Adds the force into Ft (as the
// bead-rod kernels of beadrod.h, never zeroes it; nothing when slip = 0).
void coulomb_force(double Fn, double friction, double slip, const double ut[3], double kt,
                   double dt, double Ft[3]);

class HertzDamping {
 public:
  HertzDamping();
  double alpha(double e) const;    // e in [emin(), 1]
  double emin() const { return ee.back(); }
  double max_overlap(double alpha) const;    // largest dimensionless overlap x
  // integrates the dimensionless contact: returns e, and its largest overlap in xmax
  static double rebound(double alpha, double *xmax = nullptr);

 private:
  std::vector<double> al, ee, xm;
};

}    // namespace vf

#endif
