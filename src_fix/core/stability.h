// Largest eigenvalue of a symmetric operator by the Lanczos method, engine-neutral: used for the
// stable time step of an explicit integrator (omega_max^2 = largest eigenvalue of the
// mass-scaled stiffness M^-1/2 K M^-1/2; docs/fix_beadrod.md, time-step safety).
#ifndef VF_STABILITY_H
#define VF_STABILITY_H

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace vf {

// Largest eigenvalue of the symmetric tridiagonal matrix with diagonal alpha and off-diagonal
// beta (beta[k] couples k and k+1), by Sturm-sequence bisection.
double tridiag_max_eigenvalue(const std::vector<double> &alpha, const std::vector<double> &beta);

// Unit eigenvector of that matrix for an eigenvalue theta (inverse iteration).
std::vector<double> tridiag_eigenvector(const std::vector<double> &alpha,
                                        const std::vector<double> &beta, double theta);

// Lanczos with full re-orthogonalisation on vectors of local length n (a distributed vector:
// `sum(v, m)` sums m values over the ranks in place). `apply(z, y)` sets y = A z. Starts from
// `start`, runs at most `maxiter` steps; returns the largest Ritz value (a lower bound of the largest
// eigenvalue, converging to it from below) and its Ritz vector in `ritz` (unit length).
double lanczos_max(int n, const std::function<void(const double *, double *)> &apply,
                   const std::function<void(double *, int)> &sum,
                   const std::vector<double> &start, int maxiter, std::vector<double> &ritz);

/* ----------------------------------------------------------------------
   The stable time step of bead-rod fibers (fix beadrod on every engine). Velocity Verlet is
   stable while every mode of the mass-scaled stiffness A = M^-1/2 K M^-1/2 (bead mass for
   translations, 0.4 m r^2 for rotations) has omega^2 = lambda below the limit of the step.
   The largest lambda is found by Lanczos iterations on A, applied as central differences of
   the fiber loads at the current configuration; the accepted step is STEP_SAFETY x the stable
   step of it. An engine supplies its beads, its reductions over ranks and a load evaluation.
------------------------------------------------------------------------- */

constexpr double STEP_SAFETY = 0.9;    // accepted step / stable step of the largest eigenvalue

struct StiffnessMode {     // the highest mode of the mass-scaled stiffness
  double lambda;           // its squared angular frequency
  double share[4];         // fractions of its elastic energy: axial, bending, torsion, alignment
  double rotation;         // fraction of its kinetic energy in bead rotation
};

struct StiffnessProbe {    // this rank's part of the fibers
  std::vector<int64_t> tag;          // the beads (atom IDs; they seed the start vector)
  std::vector<double *> x, quat;     // their positions and orientations: moved and restored
  std::vector<double> mass, radius;
  double rodmin = 0.0;               // shortest rest rod (sets the probe displacement)
  std::function<void(double *v, int n)> sum;    // sum over the ranks, in place
  std::function<double(double)> max;            // largest over the ranks
  // the loads at the current positions and orientations: force and torque (6 values) per bead
  // of tag into load, the elastic energies (axial, bending, torsion, alignment; summed over
  // the ranks) into energy
  std::function<void(double *load, double energy[4])> evaluate;
};

// the highest mode of the probed fibers (collective); positions and orientations are restored
StiffnessMode highest_mode(const StiffnessProbe &probe);

// "axial mode", ...: the term with the largest share
std::string mode_name(const StiffnessMode &m);
// "its elastic energy 98 % axial, ...; 0 % of its kinetic energy in bead rotation"
std::string mode_details(const StiffnessMode &m);
// the accepted step of a squared mode frequency lambda, damping retardation time tau
double accepted_step(double lambda, double tau);

enum class StepRule { ERROR, WARN, AUTO };    // fix beadrod dtcheck error|warn|auto

struct StepCheck {
  double scale[3];               // stiffness factors to run with: axial, bending, torsion
  double dt_stable[2];           // accepted step, and that of the bending springs alone
  std::string limiting;          // the name of the limiting mode
  std::vector<std::string> notes;    // what dtcheck auto scaled, for the log
  std::string error;             // stop the run with this message (empty: none)
  std::string warning;           // warn (dtcheck warn)
};

// The time-step check of step dt: the highest modes with the user's stiffness factors (mode:
// the highest mode of given factors axial, bending, torsion; collective) and, with
// StepRule::AUTO, the axial and torsion/alignment factors lowered until the step is accepted
// (the bending stiffness is never softened). Messages start "Fix beadrod".
StepCheck check_step(double dt, double tau, StepRule rule, const double scale_user[3],
                     const std::function<StiffnessMode(double, double, double)> &mode);

// the log line of a check: "fix beadrod: largest stable step ..." (ends with a newline)
std::string step_report(const double dt_stable[2], const std::string &limiting, double dt,
                        const double scale[3]);

// a number as the shortest text that reads back to it (the `{}` of fmt, which LAMMPS prints)
std::string shortest(double v);
// printf %.<digits>g
std::string general(double v, int digits = 6);

}    // namespace vf

#endif
