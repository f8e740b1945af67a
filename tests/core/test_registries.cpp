// Core unit tests of the law registries (src_fix/core/registry.h): lookup by name, the error
// text of an unknown name (it lists the known ones), the order the docs list, and every
// registered drag and torque law against the enum-switch implementation it replaced (kept here
// as the reference, ref::): the same force, Re_p and stiffness bit for bit on
// random inputs (all angles, 1e-4 <= Re_p <= 1e4, V = 0), and the same stated Re_p range.
#include "check.h"
#include "fluid_drag.h"
#include "impact.h"
#include "registry.h"
#include "vec3.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

using namespace vf;
using vf_test::uniform;

namespace ref {

// the drag and torque laws as they were before the registries: an enum and a switch
enum class Drag { PAPER, STOKES, STOKES_RFT, COTTON, SPHERE };
enum class Torque { NONE, STOKES, LUKERCHENKO };

void law_range(Drag law, double &lo, double &hi)
{
  switch (law) {
    case Drag::PAPER: lo = 1e-3; hi = 1e3; break;
    case Drag::STOKES:
    case Drag::STOKES_RFT: lo = 0.0; hi = 1.0; break;
    case Drag::COTTON: lo = 0.07; hi = 3.0; break;
    default: lo = 0.0; hi = 2e5; break;
  }
}

double fiber_drag(Drag law, double rho, double mu, double D, double l, double Lf,
                  const double vrel[3], const double t[3], double F[3], double *stiff)
{
  const double V = len3(vrel);
  const double Re = bead_reynolds(rho, mu, D, vrel);
  F[0] = F[1] = F[2] = 0.0;
  if (stiff) *stiff = 0.0;
  if (law == Drag::SPHERE) return sphere_drag(rho, mu, D, vrel, F, stiff);
  const bool stokes = law == Drag::STOKES || law == Drag::STOKES_RFT;
  if (V == 0.0 && !stokes) return 0.0;
  double vt[3], vn[3];
  scale3(dot3(vrel, t), t, vt);
  sub3(vrel, vt, vn);
  double kn, kt;
  if (stokes) {
    const double lg = std::log(Lf / D);
    const double cn = law == Drag::STOKES ? 0.0 : 0.5, ct = law == Drag::STOKES ? 0.0 : -0.5;
    kn = 4.0 * PI * mu * l / (lg + cn);
    kt = 2.0 * PI * mu * l / (lg + ct);
    if (stiff) *stiff = std::max(kn, kt);
  } else {
    const double Rs = std::max(Re, 1e-300);
    double cdn, cdt, slope;
    if (law == Drag::PAPER) {
      paper_coefficients(Rs, std::min(1.0, std::fabs(dot3(vrel, t)) / V), cdn, cdt);
      slope = PAPER_STIFFNESS_FACTOR - 1.0;
    } else {
      cdn = cotton_cd(Rs);
      cdt = 0.5 * cdn;
      slope = 1.0 - (Rs < 0.8 ? 0.825 : 0.876);
    }
    kn = 0.5 * rho * cdn * D * l * V;
    kt = 0.5 * rho * cdt * D * l * V;
    if (stiff) *stiff = (1.0 + slope) * std::max(kn, kt);
  }
  if (V == 0.0) return 0.0;
  for (int d = 0; d < 3; d++) F[d] = kn * vn[d] + kt * vt[d];
  return Re;
}

double torque_stiffness(Torque law, double mu, double D, double Re_p)
{
  if (law == Torque::NONE) return 0.0;
  double k = PI * mu * D * D * D;
  if (law == Torque::LUKERCHENKO) k *= 1.0 + 0.0044 * std::sqrt(std::max(0.0, Re_p));
  return k;
}

}    // namespace ref

namespace {

const double MU = 1.8e-5;

bool contains(const std::string &s, const std::string &part)
{
  return s.find(part) != std::string::npos;
}

template <class Entry> void check_unknown(const Registry<Entry> &reg, const char *expected)
{
  CHECK(reg.find("no-such-law") == nullptr);
  std::string what;
  try {
    reg.get("no-such-law");
  } catch (std::invalid_argument &e) {
    what = e.what();
  }
  if (!CHECK(what == expected)) std::printf("  got: %s\n  want: %s\n", what.c_str(), expected);
  for (const Entry &e : reg.entries()) {
    CHECK(reg.find(e.name) == &e);
    CHECK(&reg.get(e.name) == &e);
    CHECK(&reg.entries()[reg.index(e)] == &e);
    CHECK(std::strlen(e.description) > 10 && !std::strchr(e.description, '\n'));
  }
}

void test_lookup()
{
  CHECK(drag_laws().names() == "paper, stokes, stokes/rft, cotton, sphere");
  CHECK(torque_laws().names() == "no, stokes, lukerchenko");
  CHECK(wall_models().names() == "impulse, hertz");
  check_unknown(drag_laws(), "unknown drag law 'no-such-law': the known drag laws are paper, "
                             "stokes, stokes/rft, cotton, sphere");
  check_unknown(torque_laws(), "unknown torque law 'no-such-law': the known torque laws are no, "
                               "stokes, lukerchenko");
  check_unknown(wall_models(), "unknown wall model 'no-such-law': the known wall models are "
                               "impulse, hertz");
  // names are matched exactly (no prefix, no case folding)
  CHECK(drag_laws().find("stokes/") == nullptr && drag_laws().find("Paper") == nullptr);
  CHECK(wall_models().get("impulse").contact == WallContact::IMPULSE);
  CHECK(wall_models().get("hertz").contact == WallContact::HERTZ);
  // traits the fix reads
  for (const DragLaw &law : drag_laws().entries()) {
    CHECK(law.fiber == (std::string(law.name) != "sphere"));
    CHECK(law.slender == contains(law.name, "stokes"));
  }
  CHECK(!torque_laws().get("no").acts && torque_laws().get("stokes").acts &&
        torque_laws().get("lukerchenko").acts);
}

void test_json()
{
  const std::string j = styles_json();
  CHECK(j.front() == '{' && j.back() == '}');
  CHECK(contains(j, "\"drag\": [[\"paper\", \"") && contains(j, "\"torque\": [[\"no\", \"") &&
        contains(j, "\"wall_model\": [[\"impulse\", \""));
  for (const DragLaw &e : drag_laws().entries())
    CHECK(contains(j, "[\"" + std::string(e.name) + "\", \"" + e.description + "\"]"));
  for (const TorqueLaw &e : torque_laws().entries())
    CHECK(contains(j, "[\"" + std::string(e.name) + "\", \"" + e.description + "\"]"));
  for (const WallModel &e : wall_models().entries())
    CHECK(contains(j, "[\"" + std::string(e.name) + "\", \"" + e.description + "\"]"));
}

bool same(double a, double b)
{
  return a == b || (std::isnan(a) && std::isnan(b));
}

void test_drag_against_reference()
{
  const std::pair<const char *, ref::Drag> laws[] = {
      {"paper", ref::Drag::PAPER}, {"stokes", ref::Drag::STOKES},
      {"stokes/rft", ref::Drag::STOKES_RFT}, {"cotton", ref::Drag::COTTON},
      {"sphere", ref::Drag::SPHERE}};
  CHECK(drag_laws().entries().size() == 5);
  int differ = 0;
  for (const auto &[name, old] : laws) {
    const DragLaw &law = drag_laws().get(name);
    double lo, hi;
    ref::law_range(old, lo, hi);
    CHECK(law.re_lo == lo && law.re_hi == hi);
    for (int rep = 0; rep < 400; rep++) {
      const double rho = uniform(0.5, 2.0), D = uniform(5e-6, 5e-5), l = uniform(2e-5, 2e-4);
      const double Lf = uniform(1e-3, 2e-2);
      double t[3], v[3];
      do {
        for (double &c : t) c = uniform(-1.0, 1.0);
      } while (len3(t) < 0.1);
      normalize3(t);
      for (double &c : v) c = uniform(-1.0, 1.0);
      if (rep % 7 == 0) v[0] = v[1] = v[2] = 0.0;    // at rest
      if (rep % 11 == 0) scale3(dot3(v, t), t, v);   // axial flow
      const double Re = std::pow(10.0, uniform(-4.0, 4.0));
      if (len3(v) > 0.0) scale3(Re * MU / (rho * D) / len3(v), v, v);
      double F[3], Fr[3], k, kr;
      F[0] = F[1] = F[2] = 0.0;    // the laws add to F
      const double R = fiber_drag(law, rho, MU, D, l, Lf, v, t, F, &k);
      const double Rr = ref::fiber_drag(old, rho, MU, D, l, Lf, v, t, Fr, &kr);
      bool ok = same(R, Rr) && same(k, kr);
      for (int d = 0; d < 3; d++) ok = ok && same(F[d], Fr[d]);
      // without the optional outputs
      F[0] = F[1] = F[2] = 0.0;
      fiber_drag(law, rho, MU, D, l, Lf, v, t, F);
      for (int d = 0; d < 3; d++) ok = ok && same(F[d], Fr[d]);
      if (!CHECK(ok) && differ++ < 3) std::printf("  law %s differs at Re_p %.6g\n", name, Rr);
    }
  }
}

void test_torque_against_reference()
{
  const std::pair<const char *, ref::Torque> laws[] = {
      {"no", ref::Torque::NONE}, {"stokes", ref::Torque::STOKES},
      {"lukerchenko", ref::Torque::LUKERCHENKO}};
  CHECK(torque_laws().entries().size() == 3);
  for (const auto &[name, old] : laws) {
    const TorqueLaw &law = torque_laws().get(name);
    for (int rep = 0; rep < 100; rep++) {
      const double D = uniform(5e-6, 5e-5), Re = rep == 0 ? 0.0 : std::pow(10.0, uniform(-4.0, 4.0));
      CHECK(torque_stiffness(law, MU, D, Re) == ref::torque_stiffness(old, MU, D, Re));
    }
  }
}

}    // namespace

int main()
{
  test_lookup();
  test_json();
  test_drag_against_reference();
  test_torque_against_reference();
  return vf_test::finish("test_registries");
}
