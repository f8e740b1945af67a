#include "stability.h"

#include "beadrod.h"
#include "vec3.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace vf {

// number of eigenvalues of the tridiagonal matrix below x (Sturm sequence)
static int count_below(const std::vector<double> &a, const std::vector<double> &b, double x,
                       double tiny)
{
  int count = 0;
  double q = 1.0;
  for (size_t k = 0; k < a.size(); k++) {
    q = a[k] - x - (k > 0 ? b[k - 1] * b[k - 1] / q : 0.0);
    if (q == 0.0) q = -tiny;
    if (q < 0.0) count++;
  }
  return count;
}

double tridiag_max_eigenvalue(const std::vector<double> &alpha, const std::vector<double> &beta)
{
  const int n = (int) alpha.size();
  if (n == 0) return 0.0;
  double lo = alpha[0], hi = alpha[0];
  for (int k = 0; k < n; k++) {    // Gershgorin interval
    const double r = (k > 0 ? std::fabs(beta[k - 1]) : 0.0) + (k + 1 < n ? std::fabs(beta[k]) : 0.0);
    lo = std::min(lo, alpha[k] - r);
    hi = std::max(hi, alpha[k] + r);
  }
  const double tiny = 1e-300 + 1e-30 * std::max(std::fabs(lo), std::fabs(hi));
  for (int it = 0; it < 200 && hi - lo > 1e-15 * std::max(std::fabs(lo), std::fabs(hi)); it++) {
    const double mid = 0.5 * (lo + hi);
    if (count_below(alpha, beta, mid, tiny) == n) hi = mid;    // all below mid
    else lo = mid;
  }
  return hi;
}

std::vector<double> tridiag_eigenvector(const std::vector<double> &alpha,
                                        const std::vector<double> &beta, double theta)
{
  const int n = (int) alpha.size();
  std::vector<double> y(n, 1.0), c(n), d(n);
  double scale = std::fabs(theta);
  for (int k = 0; k < n; k++) scale = std::max(scale, std::fabs(alpha[k]));
  const double sigma = theta + 1e-12 * (scale > 0.0 ? scale : 1.0);
  for (int it = 0; it < 4; it++) {
    // Thomas algorithm for (T - sigma I) x = y; the matrix is negative definite for
    // sigma above the largest eigenvalue, so no pivoting is needed
    double piv = alpha[0] - sigma;
    c[0] = n > 1 ? beta[0] / piv : 0.0;
    d[0] = y[0] / piv;
    for (int k = 1; k < n; k++) {
      piv = alpha[k] - sigma - beta[k - 1] * c[k - 1];
      if (piv == 0.0) piv = -1e-300;
      c[k] = k + 1 < n ? beta[k] / piv : 0.0;
      d[k] = (y[k] - beta[k - 1] * d[k - 1]) / piv;
    }
    y[n - 1] = d[n - 1];
    for (int k = n - 2; k >= 0; k--) y[k] = d[k] - c[k] * y[k + 1];
    double norm = 0.0;
    for (double v : y) norm += v * v;
    norm = std::sqrt(norm);
    for (double &v : y) v /= norm;
  }
  return y;
}

namespace {
constexpr int BLOCK = 2048;    // entries of w kept in cache while the basis streams past

// h[i] = basis_i . w for i < m (local parts), one pass over the basis
void project(const std::vector<double> &basis, int n, int m, const double *w, double *h)
{
  for (int i = 0; i < m; i++) h[i] = 0.0;
  for (int k0 = 0; k0 < n; k0 += BLOCK) {
    const int k1 = std::min(n, k0 + BLOCK);
    for (int i = 0; i < m; i++) {
      const double *u = &basis[(size_t) i * n];
      double s = 0.0;
      for (int k = k0; k < k1; k++) s += u[k] * w[k];
      h[i] += s;
    }
  }
}

// w -= sum_i h[i] basis_i, one pass over the basis
void subtract(const std::vector<double> &basis, int n, int m, const double *h, double *w)
{
  for (int k0 = 0; k0 < n; k0 += BLOCK) {
    const int k1 = std::min(n, k0 + BLOCK);
    for (int i = 0; i < m; i++) {
      const double *u = &basis[(size_t) i * n];
      const double c = h[i];
      for (int k = k0; k < k1; k++) w[k] -= c * u[k];
    }
  }
}

double local_dot(int n, const double *u, const double *v)
{
  double s = 0.0;
  for (int k = 0; k < n; k++) s += u[k] * v[k];
  return s;
}
}    // namespace

double lanczos_max(int n, const std::function<void(const double *, double *)> &apply,
                   const std::function<void(double *, int)> &sum,
                   const std::vector<double> &start, int maxiter, std::vector<double> &ritz)
{
  std::vector<double> basis, alpha, beta, w(n), h;    // basis: vector j at j * n
  double norm = local_dot(n, start.data(), start.data());
  sum(&norm, 1);
  norm = std::sqrt(norm);
  ritz.assign(n, 0.0);
  if (!(norm > 0.0) || maxiter < 1) return 0.0;
  basis.reserve((size_t) n * maxiter);
  for (double x : start) basis.push_back(x / norm);
  for (int j = 0; j < maxiter; j++) {
    const double *v = &basis[(size_t) j * n];
    apply(v, w.data());
    // the three-term recurrence: w = A v_j - alpha_j v_j - beta_(j-1) v_(j-1)
    double a = local_dot(n, v, w.data());
    sum(&a, 1);
    alpha.push_back(a);
    const double *vp = j > 0 ? &basis[(size_t) (j - 1) * n] : nullptr;
    for (int k = 0; k < n; k++) w[k] -= a * v[k] + (vp ? beta[j - 1] * vp[k] : 0.0);
    // full re-orthogonalisation against the whole basis in one block (one reduction); a second
    // pass only if the first removed more than half of w's square norm ("twice is enough")
    const int m = j + 1;
    h.assign(m + 1, 0.0);
    double before = 0.0, b = 0.0;
    for (int pass = 0; pass < 2; pass++) {
      project(basis, n, m, w.data(), h.data());
      h[m] = local_dot(n, w.data(), w.data());
      sum(h.data(), m + 1);
      if (pass == 0) before = h[m];
      subtract(basis, n, m, h.data(), w.data());
      b = local_dot(n, w.data(), w.data());
      sum(&b, 1);
      if (b > 0.5 * before) break;
    }
    b = std::sqrt(b);
    const double scale = std::fabs(a) + (beta.empty() ? 0.0 : beta.back());
    if (j + 1 == maxiter || !(b > 1e-10 * scale)) break;    // Krylov space exhausted
    beta.push_back(b);
    for (int k = 0; k < n; k++) basis.push_back(w[k] / b);
  }
  beta.resize(alpha.size() - 1);
  const double theta = tridiag_max_eigenvalue(alpha, beta);
  const std::vector<double> y = tridiag_eigenvector(alpha, beta, theta);
  for (size_t j = 0; j < alpha.size(); j++) {
    const double *u = &basis[j * n];
    for (int k = 0; k < n; k++) ritz[k] += y[j] * u[k];
  }
  return theta;
}

/* ---------------------------------------------------------------------- */

namespace {
constexpr int LANCZOS_STEPS = 60;    // iterations (the top Ritz value converges from below)
constexpr double PROBE = 1.0e-6;     // finite-difference displacement / shortest rod
const char *const TERM[4] = {"axial", "bending", "torsion", "bead alignment"};

// deterministic start vector component of a bead and degree of freedom (rank independent)
double start_component(int64_t tag, int k)
{
  uint64_t z = (uint64_t) tag * 6u + (uint64_t) k + 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return (double) (z >> 11) / 4503599627370496.0 - 1.0;    // [-1, 1)
}

// y = A z and, per energy term, p = z^T A_term z (second differences of the energies; e0 the
// energies at the unperturbed state). z, y: 6 values (translation, rotation) per bead.
void apply_stiffness(const StiffnessProbe &pr, const double *z, double *y, double p[4],
                     const double e0[4])
{
  const int n = (int) pr.tag.size();
  std::vector<double> sm(n), sj(n), x0(3 * n), q0(4 * n), fpm(12 * n), load(6 * n);
  double big = 0.0;
  for (int a = 0; a < n; a++) {
    sm[a] = std::sqrt(pr.mass[a]);
    sj[a] = std::sqrt(0.4 * pr.mass[a]) * pr.radius[a];
    for (int k = 0; k < 3; k++) {
      big = std::max(big, std::fabs(z[6 * a + k]) / sm[a]);
      big = std::max(big, std::fabs(z[6 * a + 3 + k]) * pr.radius[a] / sj[a]);
    }
  }
  const double bigall = pr.max(big);
  if (!(bigall > 0.0)) {
    for (int k = 0; k < 6 * n; k++) y[k] = 0.0;
    for (int t = 0; t < 4; t++) p[t] = 0.0;
    return;
  }
  const double c = PROBE * pr.rodmin / bigall;
  for (int a = 0; a < n; a++) {
    for (int k = 0; k < 3; k++) x0[3 * a + k] = pr.x[a][k];
    for (int k = 0; k < 4; k++) q0[4 * a + k] = pr.quat[a][k];
  }
  double e[2][4];
  for (int side = 0; side < 2; side++) {
    const double sgn = side == 0 ? c : -c;
    for (int a = 0; a < n; a++) {
      double th[3];
      for (int k = 0; k < 3; k++) {
        pr.x[a][k] = x0[3 * a + k] + sgn * z[6 * a + k] / sm[a];
        th[k] = sgn * z[6 * a + 3 + k] / sj[a];
      }
      quat_turn(th, &q0[4 * a], pr.quat[a]);
    }
    pr.evaluate(load.data(), e[side]);
    for (int a = 0; a < n; a++)
      for (int k = 0; k < 6; k++) fpm[12 * a + 6 * side + k] = load[6 * a + k];
  }
  for (int a = 0; a < n; a++) {
    for (int k = 0; k < 3; k++) pr.x[a][k] = x0[3 * a + k];
    for (int k = 0; k < 4; k++) pr.quat[a][k] = q0[4 * a + k];
    for (int k = 0; k < 6; k++)
      y[6 * a + k] = -(fpm[12 * a + k] - fpm[12 * a + 6 + k]) / (2.0 * c) / (k < 3 ? sm[a] : sj[a]);
  }
  for (int t = 0; t < 4; t++) p[t] = (e[0][t] + e[1][t] - 2.0 * e0[t]) / (c * c);
}
}    // namespace

StiffnessMode highest_mode(const StiffnessProbe &pr)
{
  const int nb = (int) pr.tag.size(), n = 6 * nb;
  double nall = n;
  pr.sum(&nall, 1);
  double e0[4], p[4];
  std::vector<double> load(n);
  pr.evaluate(load.data(), e0);
  std::vector<double> start(n), ritz, y(n);
  for (int a = 0; a < nb; a++)
    for (int k = 0; k < 6; k++) start[6 * a + k] = start_component(pr.tag[a], k);
  auto apply = [&](const double *z, double *out) { apply_stiffness(pr, z, out, p, e0); };
  StiffnessMode m;
  m.lambda = lanczos_max(n, apply, pr.sum, start, (int) std::min<double>(LANCZOS_STEPS, nall), ritz);
  apply_stiffness(pr, ritz.data(), y.data(), p, e0);
  double rot = 0.0;
  for (int a = 0; a < nb; a++)
    for (int k = 3; k < 6; k++) rot += ritz[6 * a + k] * ritz[6 * a + k];
  pr.sum(&rot, 1);
  m.rotation = rot;
  double ptot = 0.0;
  for (int t = 0; t < 4; t++) ptot += std::max(p[t], 0.0);
  for (int t = 0; t < 4; t++) m.share[t] = ptot > 0.0 ? std::max(p[t], 0.0) / ptot : 0.0;
  return m;
}

std::string mode_name(const StiffnessMode &m)
{
  int top = 0;
  for (int t = 1; t < 4; t++)
    if (m.share[t] > m.share[top]) top = t;
  return std::string(TERM[top]) + " mode";
}

std::string mode_details(const StiffnessMode &m)
{
  char buf[256];
  std::snprintf(buf, sizeof buf, "its elastic energy %.0f %% axial, %.0f %% bending, %.0f %% "
                "torsion, %.0f %% bead alignment; %.0f %% of its kinetic energy in bead rotation",
                100 * m.share[0], 100 * m.share[1], 100 * m.share[2], 100 * m.share[3],
                100 * m.rotation);
  return buf;
}

double accepted_step(double lambda, double tau)
{
  return STEP_SAFETY * stable_dt(std::sqrt(lambda), tau);
}

StepCheck check_step(double dt, double tau, StepRule rule, const double scale_user[3],
                     const std::function<StiffnessMode(double, double, double)> &mode)
{
  StepCheck c{};
  // every run starts from the user's factors: dtcheck auto adapts them to this run's step
  const double ok = std::pow(stable_omega(dt / STEP_SAFETY, tau), 2);
  // the largest factor s <= 1 on a knob (0: axial, 1: torsion and alignment, 2: both) that
  // brings the highest lambda to ok. lambda(s) is convex and increasing, so Newton steps from
  // s = 1, with the slope from the mode's energy shares, approach it from above.
  auto soften = [&](int knob, double sa, double sb, double st, double &factor) {
    const double aim = 0.97 * ok;
    double s = 1.0;
    for (int it = 0; it < 40; it++) {
      const StiffnessMode m = mode(knob != 1 ? s * sa : sa, sb, knob != 0 ? s * st : st);
      if (m.lambda <= ok) {
        const double p10 = std::pow(10.0, std::floor(std::log10(s)) - 3);
        factor = std::floor(s / p10) * p10;    // 4 digits, rounded down: rank independent
        return true;
      }
      const double share = (knob != 1 ? m.share[0] : 0.0) +
          (knob != 0 ? m.share[2] + m.share[3] : 0.0);
      const double slope = share * m.lambda / s;
      double next = slope > 0.0 ? s - (m.lambda - aim) / slope : 0.5 * s;
      next = std::min(std::max(next, 0.01 * s), 0.95 * s);
      s = next;
    }
    c.error = "Fix beadrod dtcheck auto could not find stiffness factors for timestep " +
        shortest(dt) + " s";
    return false;
  };
  double sa = scale_user[0], sb = scale_user[1], st = scale_user[2];
  const StiffnessMode bend = mode(0.0, sb, 0.0);
  StiffnessMode full = mode(sa, sb, st);
  if (rule == StepRule::AUTO && full.lambda > ok) {
    if (bend.lambda > ok) {
      const std::string limit = general(accepted_step(bend.lambda, tau));
      c.error = "Fix beadrod timestep " + shortest(dt) + " s exceeds the largest stable step of "
          "the bending mode, " + limit + " s (" + mode_details(bend) + "), which dtcheck auto "
          "does not soften; use timestep <= " + limit + ", fewer and longer rods, or "
          "scale/bending (which changes the bending statics)";
      return c;
    }
    double f = 1.0;
    if (mode(0.0, sb, st).lambda > ok) {
      if (!soften(1, 0.0, sb, st, f)) return c;
      st *= f;
      c.notes.push_back("fix beadrod: dtcheck auto scales the torsion and bead alignment "
                        "stiffness by " + general(st / scale_user[2]) + " for timestep " +
                        shortest(dt) + " s\n");
    }
    if (mode(sa, sb, 0.0).lambda > ok) {
      if (!soften(0, sa, sb, 0.0, f)) return c;
      sa *= f;
      c.notes.push_back("fix beadrod: dtcheck auto scales the axial stiffness by " +
                        general(sa / scale_user[0]) + " for timestep " + shortest(dt) + " s\n");
    }
    if (mode(sa, sb, st).lambda > ok) {
      if (!soften(2, sa, sb, st, f)) return c;
      sa *= f;
      st *= f;
      c.notes.push_back("fix beadrod: dtcheck auto scales both further by " + general(f) +
                        " (coupled axial and rotation modes)\n");
    }
    full = mode(sa, sb, st);
  }
  c.scale[0] = sa;
  c.scale[1] = sb;
  c.scale[2] = st;
  c.dt_stable[0] = accepted_step(full.lambda, tau);
  c.dt_stable[1] = accepted_step(bend.lambda, tau);
  c.limiting = mode_name(full);
  if (dt > c.dt_stable[0]) {
    std::string trade = "the scale/axial, scale/torsion or dtcheck auto trade";
    if (full.share[1] >= 0.5)
      trade = "fewer and longer rods, or scale/bending (which changes the bending statics)";
    const std::string msg = "Fix beadrod timestep " + shortest(dt) + " s exceeds the largest "
        "stable step of the " + c.limiting + ", " + general(c.dt_stable[0]) + " s (" +
        mode_details(full) + "); use timestep <= " + general(c.dt_stable[0]) + " or " + trade;
    if (rule == StepRule::WARN) c.warning = msg;
    else c.error = msg;
  }
  return c;
}

std::string step_report(const double dt_stable[2], const std::string &limiting, double dt,
                        const double scale[3])
{
  return "fix beadrod: largest stable step " + general(dt_stable[0]) + " s (" + limiting +
      "), of the bending springs alone " + general(dt_stable[1]) + " s; timestep " +
      shortest(dt) + " s; stiffness scales axial " + general(scale[0]) + " bending " +
      general(scale[1]) + " torsion " + general(scale[2]) + "\n";
}

std::string general(double v, int digits)
{
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

std::string shortest(double v)
{
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  if (v == 0.0) return std::signbit(v) ? "-0" : "0";
  char buf[64];
  int p = 1;
  for (; p < 17; p++) {    // the fewest significant digits that read back to v
    std::snprintf(buf, sizeof buf, "%.*e", p - 1, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  std::snprintf(buf, sizeof buf, "%.*e", p - 1, v);
  std::string s(buf), digits;
  const size_t e = s.find('e');
  for (size_t k = 0; k < e; k++)
    if (s[k] >= '0' && s[k] <= '9') digits += s[k];
  const int exp10 = std::atoi(s.c_str() + e + 1);
  const std::string sign = v < 0 ? "-" : "";
  const int nd = (int) digits.size();
  if (exp10 < -4 || exp10 >= 16) {    // 1.5e-07, 1e+16
    char ebuf[16];
    std::snprintf(ebuf, sizeof ebuf, "e%c%02d", exp10 < 0 ? '-' : '+', std::abs(exp10));
    return sign + digits.substr(0, 1) + (nd > 1 ? "." + digits.substr(1) : "") + ebuf;
  }
  if (exp10 < 0) return sign + "0." + std::string(-exp10 - 1, '0') + digits;
  if (nd <= exp10 + 1) return sign + digits + std::string(exp10 + 1 - nd, '0');
  return sign + digits.substr(0, exp10 + 1) + "." + digits.substr(exp10 + 1);
}

}    // namespace vf
