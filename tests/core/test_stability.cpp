// Core unit tests of the time-step bounds (src_fix/core/beadrod.h stable_dt/stable_omega and
// src_fix/core/stability.*):
//  - stable_dt(omega, tau) is the edge of stability of velocity Verlet (the LAMMPS scheme: half
//    kick, drift, force with the half-step velocity, half kick) for x'' = -omega^2 (x + tau x'):
//    the amplification matrix has spectral radius <= 1 + 1e-9 at 0.999 dt and > 1 + 1e-4 at
//    1.001 dt; stable_omega is its inverse (1e-12); tau = 0 gives 2/omega exactly;
//  - the tridiagonal eigenvalue bisection and inverse iteration against the closed form of the
//    (-1, 2, -1) matrix, lambda_max = 2 - 2 cos(n pi/(n+1)) (1e-12), eigenvector residual 1e-9;
//  - Lanczos on the mass-scaled stiffness of a chain of springs (free ends, unequal masses)
//    against a dense Jacobi eigenvalue solution (1e-10), the Ritz vector's residual 1e-6,
//    and the Ritz value a lower bound;
//  - the fiber probe (highest_mode) on a free chain of N equal beads joined by isotropic
//    springs k, whose highest mode is lambda = (k/m)(2 + 2 cos(pi/N)) (1e-6: central
//    differences of the loads), all its energy in the term of the springs, none of its kinetic
//    energy in rotation; with stiff rotational springs k_r on the beads the highest mode is
//    theirs, k_r/(0.4 m r^2), all rotation; positions and orientations come back unchanged;
//  - check_step on modes of known stiffness: the step accepted, an error naming the limiting
//    mode (dtcheck error), a warning (warn), dtcheck auto softening the axial springs until the
//    step is accepted and refusing a bending-limited step; shortest() as LAMMPS prints numbers.
#include "beadrod.h"
#include "check.h"
#include "stability.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

using namespace vf;
using vf_test::uniform;

namespace {

// Spectral radius of velocity Verlet as LAMMPS runs it on x'' = -w^2 (x + tau v): the force
// of step n+1 is computed after the drift, with the half-step velocity vh_n in the atom arrays:
// vh_n = vh_(n-1) + dt f_n, x_(n+1) = x_n + dt vh_n, f_(n+1) = -w^2 (x_(n+1) + tau vh_n).
// On the state (x_n, vh_(n-1)) one step is linear: its 2x2 matrix's eigenvalues in closed form.
double verlet_radius(double dt, double w, double tau)
{
  double M[2][2];
  for (int c = 0; c < 2; c++) {
    const double x = c == 0, vh = c == 1;
    const double vh1 = vh + dt * (-w * w * (x + tau * vh));
    const double x1 = x + dt * vh1;
    M[0][c] = x1, M[1][c] = vh1;
  }
  const double tr = M[0][0] + M[1][1], det = M[0][0] * M[1][1] - M[0][1] * M[1][0];
  const std::complex<double> disc = std::sqrt(std::complex<double>(tr * tr / 4.0 - det));
  return std::max(std::abs(tr / 2.0 + disc), std::abs(tr / 2.0 - disc));
}

void test_stable_dt()
{
  CHECK_REL(stable_dt(3.0, 0.0), 2.0 / 3.0, 1e-15);
  CHECK(stable_dt(0.0, 1.0) == HUGE_VAL);
  for (double w : {1.0, 1e5, 3e7})
    for (double z : {0.0, 0.05, 0.5, 2.0}) {
      const double tau = 2.0 * z / w, dt = stable_dt(w, tau);
      CHECK_REL(dt, 2.0 / w * (std::sqrt(1.0 + z * z) - z), 1e-14);
      CHECK_REL(stable_omega(dt, tau), w, 1e-12);
      // the edge of stability of the LAMMPS velocity-Verlet map
      const double below = verlet_radius(0.999 * dt, w, tau), above = verlet_radius(1.001 * dt, w, tau);
      if (!CHECK(below <= 1.0 + 1e-9) || !CHECK(above > 1.0 + 1e-4))
        std::printf("  w %g z %g: radius %.9f at 0.999 dt, %.9f at 1.001 dt\n", w, z, below, above);
    }
}

std::vector<double> apply_T(const std::vector<double> &a, const std::vector<double> &b,
                            const std::vector<double> &y)
{
  const size_t n = a.size();
  std::vector<double> r(n);
  for (size_t k = 0; k < n; k++)
    r[k] = a[k] * y[k] + (k > 0 ? b[k - 1] * y[k - 1] : 0.0) + (k + 1 < n ? b[k] * y[k + 1] : 0.0);
  return r;
}

void test_tridiagonal()
{
  for (int n : {1, 2, 7, 50, 400}) {
    std::vector<double> a(n, 2.0), b(n > 0 ? n - 1 : 0, -1.0);
    const double lmax = tridiag_max_eigenvalue(a, b);
    CHECK_REL(lmax, 2.0 - 2.0 * std::cos(n * PI / (n + 1.0)), 1e-12);
    const std::vector<double> y = tridiag_eigenvector(a, b, lmax);
    const std::vector<double> Ty = apply_T(a, b, y);
    double res = 0.0, nrm = 0.0;
    for (int k = 0; k < n; k++) res = std::max(res, std::fabs(Ty[k] - lmax * y[k])), nrm += y[k] * y[k];
    CHECK_REL(nrm, 1.0, 1e-12);
    CHECK_ABS(res, 0.0, 1e-9 * lmax);
  }
}

// largest eigenvalue of a dense symmetric matrix (cyclic Jacobi)
double jacobi_max(std::vector<std::vector<double>> A)
{
  const int n = (int) A.size();
  for (int sweep = 0; sweep < 100; sweep++) {
    double off = 0.0;
    for (int p = 0; p < n; p++)
      for (int q = p + 1; q < n; q++) off += A[p][q] * A[p][q];
    if (off < 1e-30) break;
    for (int p = 0; p < n; p++)
      for (int q = p + 1; q < n; q++) {
        if (std::fabs(A[p][q]) < 1e-300) continue;
        const double th = 0.5 * std::atan2(2.0 * A[p][q], A[q][q] - A[p][p]);
        const double c = std::cos(th), s = std::sin(th);
        for (int k = 0; k < n; k++) {    // A <- A G
          const double akp = A[k][p], akq = A[k][q];
          A[k][p] = c * akp - s * akq;
          A[k][q] = s * akp + c * akq;
        }
        for (int k = 0; k < n; k++) {    // A <- G^T A
          const double apk = A[p][k], aqk = A[q][k];
          A[p][k] = c * apk - s * aqk;
          A[q][k] = s * apk + c * aqk;
        }
      }
  }
  double m = -HUGE_VAL;
  for (int k = 0; k < n; k++) m = std::max(m, A[k][k]);
  return m;
}

void test_lanczos()
{
  // free-free chain of n masses joined by springs k_i: A = M^-1/2 K M^-1/2
  const int n = 60;
  std::vector<double> m(n), ks(n - 1);
  for (double &x : m) x = uniform(0.5, 2.0);
  for (double &x : ks) x = uniform(0.5, 2.0);
  std::vector<std::vector<double>> A(n, std::vector<double>(n, 0.0));
  for (int i = 0; i + 1 < n; i++) {
    const double s = ks[i];
    A[i][i] += s / m[i];
    A[i + 1][i + 1] += s / m[i + 1];
    A[i][i + 1] -= s / std::sqrt(m[i] * m[i + 1]);
    A[i + 1][i] -= s / std::sqrt(m[i] * m[i + 1]);
  }
  auto apply = [&](const double *z, double *y) {
    for (int i = 0; i < n; i++) {
      y[i] = 0.0;
      for (int j = 0; j < n; j++) y[i] += A[i][j] * z[j];
    }
  };
  auto dot = [&](const double *x, const double *y) {
    double s = 0.0;
    for (int i = 0; i < n; i++) s += x[i] * y[i];
    return s;
  };
  auto one_rank = [](double *, int) {};
  std::vector<double> start(n), ritz;
  for (int i = 0; i < n; i++) start[i] = (i % 2 ? 1.0 : -1.0) * uniform(0.5, 1.5);
  const double exact = jacobi_max(A);
  const double theta = lanczos_max(n, apply, one_rank, start, n, ritz);
  CHECK_REL(theta, exact, 1e-10);
  CHECK(theta <= exact * (1.0 + 1e-12));
  std::vector<double> Ar(n);
  apply(ritz.data(), Ar.data());
  double res = 0.0;
  for (int i = 0; i < n; i++) res = std::max(res, std::fabs(Ar[i] - theta * ritz[i]));
  CHECK_ABS(res, 0.0, 1e-6 * exact);
  CHECK_REL(dot(ritz.data(), ritz.data()), 1.0, 1e-10);
  // a few steps: a lower bound
  const double rough = lanczos_max(n, apply, one_rank, start, 8, ritz);
  CHECK(rough <= exact * (1.0 + 1e-12) && rough > 0.5 * exact);
  // zero start vector: 0
  std::vector<double> zero(n, 0.0);
  CHECK(lanczos_max(n, apply, one_rank, zero, 10, ritz) == 0.0);

  // a long vector (several cache blocks and a partial one): diagonal, one separated top value
  const int nl = 5003, top = 4321;
  std::vector<double> d(nl);
  for (double &x : d) x = uniform(1.0, 2.0);
  d[top] = 4.0;
  auto diag = [&](const double *z, double *y) {
    for (int i = 0; i < nl; i++) y[i] = d[i] * z[i];
  };
  std::vector<double> s0(nl);
  for (double &x : s0) x = uniform(-1.0, 1.0);
  CHECK_REL(lanczos_max(nl, diag, one_rank, s0, 60, ritz), 4.0, 1e-12);
  CHECK_REL(std::fabs(ritz[top]), 1.0, 1e-10);
}

// a free chain of n beads along x: springs k between neighbours (all three components, term 0)
// and, per bead, a rotational spring k_rot holding its orientation at the identity (term 2)
struct Chain {
  int n;
  double m = 2e-9, r = 1e-5, l = 1e-4, k = 50.0, k_rot = 0.0;
  std::vector<double> x, q;
  explicit Chain(int n_) : n(n_), x(3 * n_, 0.0), q(4 * n_, 0.0)
  {
    for (int i = 0; i < n; i++) {
      x[3 * i] = i * l;
      q[4 * i] = 1.0;
    }
  }
  StiffnessProbe probe()
  {
    StiffnessProbe p;
    for (int i = 0; i < n; i++) {
      p.tag.push_back(i + 1);
      p.x.push_back(&x[3 * i]);
      p.quat.push_back(&q[4 * i]);
      p.mass.push_back(m);
      p.radius.push_back(r);
    }
    p.rodmin = l;
    p.sum = [](double *, int) {};
    p.max = [](double v) { return v; };
    p.evaluate = [this](double *load, double e[4]) {
      for (int k4 = 0; k4 < 4; k4++) e[k4] = 0.0;
      for (int i = 0; i < 6 * n; i++) load[i] = 0.0;
      for (int i = 0; i + 1 < n; i++)
        for (int d = 0; d < 3; d++) {
          const double s = x[3 * (i + 1) + d] - x[3 * i + d] - (d == 0 ? l : 0.0);
          e[0] += 0.5 * k * s * s;
          load[6 * i + d] += k * s;
          load[6 * (i + 1) + d] -= k * s;
        }
      for (int i = 0; i < n; i++)
        for (int d = 0; d < 3; d++) {    // rotation angle ~ 2 x the vector part
          const double th = 2.0 * q[4 * i + 1 + d] * (q[4 * i] < 0 ? -1.0 : 1.0);
          e[2] += 0.5 * k_rot * th * th;
          load[6 * i + 3 + d] -= k_rot * th;
        }
    };
    return p;
  }
};

void test_probe_chain()
{
  for (int n : {2, 5, 30}) {
    Chain c(n);
    const std::vector<double> x0 = c.x, q0 = c.q;
    const StiffnessMode m = highest_mode(c.probe());
    CHECK_REL(m.lambda, c.k / c.m * (2.0 + 2.0 * std::cos(PI / n)), 1e-6);
    CHECK_REL(m.share[0], 1.0, 1e-6);
    CHECK_ABS(m.rotation, 0.0, 1e-9);
    CHECK(mode_name(m) == "axial mode");
    CHECK(c.x == x0 && c.q == q0);
    // stiff rotational springs: the highest mode turns the beads
    c.k_rot = 10.0 * c.k * c.r * c.r;
    const StiffnessMode rot = highest_mode(c.probe());
    CHECK_REL(rot.lambda, c.k_rot / (0.4 * c.m * c.r * c.r), 1e-6);
    CHECK_REL(rot.share[2], 1.0, 1e-6);
    CHECK_REL(rot.rotation, 1.0, 1e-9);
    CHECK(mode_name(rot) == "torsion mode");
    CHECK(mode_details(rot) == "its elastic energy 0 % axial, 0 % bending, 100 % torsion, 0 % "
                               "bead alignment; 100 % of its kinetic energy in bead rotation");
    // the accepted step of that mode: STEP_SAFETY x 2/omega without damping
    CHECK_REL(accepted_step(rot.lambda, 0.0), STEP_SAFETY * 2.0 / std::sqrt(rot.lambda), 1e-15);
  }
}

// modes whose lambda is linear in the stiffness factors: axial A sa, bending B sb
void test_check_step()
{
  const double A = 4e16, B = 1e14;
  int calls = 0;
  auto mode = [&](double sa, double sb, double) {
    calls++;
    StiffnessMode m{};
    m.lambda = A * sa + B * sb;
    m.share[0] = A * sa / m.lambda;
    m.share[1] = B * sb / m.lambda;
    return m;
  };
  const double user[3] = {1.0, 1.0, 1.0};
  const double dt_full = STEP_SAFETY * 2.0 / std::sqrt(A + B), dt_bend = STEP_SAFETY * 2.0 / std::sqrt(B);
  StepCheck c = check_step(0.5 * dt_full, 0.0, StepRule::ERROR, user, mode);
  CHECK(c.error.empty() && c.warning.empty() && c.notes.empty());
  CHECK_REL(c.dt_stable[0], dt_full, 1e-12);
  CHECK_REL(c.dt_stable[1], dt_bend, 1e-12);
  CHECK(c.limiting == "axial mode" && c.scale[0] == 1.0 && c.scale[2] == 1.0);
  c = check_step(2.0 * dt_full, 0.0, StepRule::ERROR, user, mode);
  CHECK(c.error.find("exceeds the largest stable step of the axial mode, " +
                     general(dt_full) + " s") != std::string::npos);
  CHECK(c.error.find("or the scale/axial, scale/torsion or dtcheck auto trade") != std::string::npos);
  c = check_step(2.0 * dt_full, 0.0, StepRule::WARN, user, mode);
  CHECK(c.error.empty() && c.warning.find("axial mode") != std::string::npos);
  // auto: the axial factor comes down until the step passes (4 digits, rounded down)
  const double dt = 0.1 * dt_bend;
  c = check_step(dt, 0.0, StepRule::AUTO, user, mode);
  CHECK(c.error.empty());
  CHECK(c.scale[0] < 1.0 && c.scale[1] == 1.0);
  CHECK(c.dt_stable[0] >= dt);
  const double ok = std::pow(2.0 * STEP_SAFETY / dt, 2);    // lambda of the accepted step
  CHECK(A * c.scale[0] + B <= ok && A * c.scale[0] * 1.01 + B > 0.97 * ok);
  CHECK(c.notes.size() == 1 && c.notes[0].find("dtcheck auto scales the axial stiffness by " +
                                               general(c.scale[0])) != std::string::npos);
  // a step beyond the bending springs: auto does not soften them
  c = check_step(2.0 * dt_bend, 0.0, StepRule::AUTO, user, mode);
  CHECK(c.error.find("exceeds the largest stable step of the bending mode") != std::string::npos);
  CHECK(c.error.find("which dtcheck auto does not soften") != std::string::npos);
  CHECK(calls > 0);
  const std::string report = step_report(c.dt_stable, "axial mode", 1e-7, user);
  CHECK(report.find("timestep 1e-07 s; stiffness scales axial 1 bending 1 torsion 1\n") !=
        std::string::npos);
}

// numbers as fmt's {} prints them (LAMMPS's log): the shortest text that reads back
void test_shortest()
{
  const std::pair<double, const char *> cases[] = {
      {1e-7, "1e-07"}, {6.6e-9, "6.6e-09"}, {1e-4, "0.0001"}, {1e-5, "1e-05"},
      {1234.5, "1234.5"}, {1e15, "1000000000000000"}, {1e16, "1e+16"}, {0.1, "0.1"},
      {-2.5e-8, "-2.5e-08"}, {1.0, "1"}, {0.0, "0"}, {1.0 / 3.0, "0.3333333333333333"}};
  for (const auto &c : cases)
    if (!CHECK(shortest(c.first) == c.second))
      std::printf("  shortest(%.17g) = %s, want %s\n", c.first, shortest(c.first).c_str(), c.second);
  for (int k = 0; k < 1000; k++) {
    const double v = std::pow(10.0, uniform(-20.0, 20.0));
    CHECK(std::strtod(shortest(v).c_str(), nullptr) == v);
  }
}

}    // namespace

int main()
{
  test_stable_dt();
  test_tridiagonal();
  test_lanczos();
  test_probe_chain();
  test_check_step();
  test_shortest();
  return vf_test::finish("test_stability");
}
