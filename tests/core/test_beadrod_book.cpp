// Core unit tests of the shared bookkeeping of fix beadrod (src_fix/core/beadrod_options.*,
// beadrod_book.*, fiber_loads.*, orientation.h turn_beads):
//  - parse_beadrod: defaults, every keyword, G from nu, and each error with its exact message or
//    the command that lacks arguments;
//  - the book: the time-step key and its reuse, accept (scales into the material), the
//    outputs (scalar, vector), the strain guard (largest strain, NaN beyond), the speed guard,
//    rest_rod_range, bead_field;
//  - the loads: slot_sum in the fixed order (prev + self) + next, add_loads over the group,
//    probe_beads / probe_loads, bead_loads equal to bead_terms into the three slots.
#include "beadrod_book.h"
#include "beadrod_options.h"
#include "check.h"
#include "fiber_loads.h"
#include "orientation.h"
#include "rest_exchange.h"

#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

using namespace vf;

namespace {

ArgError parse(const std::vector<std::string> &words, BeadRodOptions &opt)
{
  std::vector<const char *> tok;
  for (const auto &w : words) tok.push_back(w.c_str());
  return parse_beadrod((int) tok.size(), tok.data(),
                       [](const char *s) { return std::strtod(s, nullptr); }, opt);
}

std::string message(const std::vector<std::string> &words)
{
  BeadRodOptions opt;
  const ArgError e = parse(words, opt);
  return e.missing.empty() ? e.message : "missing: " + e.missing;
}

void test_options()
{
  BeadRodOptions opt;
  CHECK(parse({"1e9", "G", "4e8"}, opt).ok());
  CHECK(opt.youngs == 1e9 && opt.shear == 4e8 && opt.tau == 0.0 && opt.strain_max == 0.05 &&
        opt.speed_max == 0.0 && opt.dtcheck == StepRule::ERROR && opt.rest_straight == 0 &&
        opt.rest_given == 0 && opt.scale_user[0] == 1.0 && opt.scale_user[2] == 1.0);
  BeadRodOptions o2;
  CHECK(parse({"2e9", "nu", "0.25", "rest", "straight", "damping", "1e-5", "dtcheck", "auto",
               "strain/max", "none", "speed/max", "3", "scale/axial", "0.5", "scale/bending",
               "0.25", "scale/torsion", "0.125"}, o2).ok());
  CHECK(o2.shear == 2e9 / (2.0 * (1.0 + 0.25)));
  CHECK(o2.rest_straight == 1 && o2.rest_given == 1 && o2.tau == 1e-5 &&
        o2.dtcheck == StepRule::AUTO && o2.strain_max == 0.0 && o2.speed_max == 3.0);
  CHECK(o2.scale_user[0] == 0.5 && o2.scale_user[1] == 0.25 && o2.scale_user[2] == 0.125);

  CHECK(message({}) == "missing: fix beadrod");
  CHECK(message({"1e9", "G"}) == "missing: fix beadrod G");
  CHECK(message({"0"}) == "Fix beadrod Young's modulus must be > 0, got 0");
  CHECK(message({"1e9", "nu", "0.6"}) == "Fix beadrod Poisson's ratio nu must be in (-1, 0.5], got 0.6");
  CHECK(message({"1e9", "G", "-1"}) == "Fix beadrod shear modulus G must be > 0, got -1");
  CHECK(message({"1e9", "G", "1", "rest", "bent"}) ==
        "Fix beadrod rest must be geometry or straight, got bent");
  CHECK(message({"1e9", "G", "1", "damping", "-1"}) ==
        "Fix beadrod damping time must be >= 0, got -1");
  CHECK(message({"1e9", "G", "1", "dtcheck", "maybe"}) ==
        "Fix beadrod dtcheck must be error, warn or auto, got maybe");
  CHECK(message({"1e9", "G", "1", "speed/max", "0"}) ==
        "Fix beadrod speed/max must be > 0 or none, got 0");
  CHECK(message({"1e9", "G", "1", "scale/torsion", "2"}) ==
        "Fix beadrod scale/torsion factor must be in (0, 1], got 2");
  CHECK(message({"1e9", "G", "1", "colour", "red"}) == "Unknown fix beadrod keyword colour");
  CHECK(message({"1e9", "G", "1", "nu", "0.3"}) == "Fix beadrod takes nu or G, not both");
  CHECK(message({"1e9"}) == "Fix beadrod needs the shear modulus: keyword G or nu");
}

void test_book()
{
  BeadRodOptions opt;
  opt.tau = 2e-6;
  BeadRodBook book;
  double key[8];
  BeadRodBook::step_key(1e-7, opt, 10, 9, key);
  CHECK(key[0] == 1e-7 && key[1] == 2e-6 && key[5] == (double) StepRule::ERROR && key[7] == 9);
  CHECK(!book.step_current(key));
  StepCheck c{};
  c.scale[0] = 0.5;
  c.scale[1] = 1.0;
  c.scale[2] = 0.25;
  c.dt_stable[0] = 3e-7;
  c.dt_stable[1] = 4e-7;
  c.limiting = "axial mode";
  FiberMaterial mat{1e9, 4e8, 2e-6, 1.0, 1.0, 1.0};
  book.accept(c, key, mat);
  CHECK(book.step_current(key));
  CHECK(mat.scale_axial == 0.5 && mat.scale_bending == 1.0 && mat.scale_torsion == 0.25);
  BeadRodBook::step_key(1e-7, opt, 10, 8, key);    // a bond less: checked again
  CHECK(!book.step_current(key));
  CHECK(book.report(1e-7, mat) == step_report(c.dt_stable, c.limiting, 1e-7, c.scale));
  CHECK(book.vector(4) == 3e-7 && book.vector(5) == 4e-7);

  for (int k = 0; k < 4; k++) book.energy_all[k] = k + 1.0;
  CHECK(book.scalar() == 10.0 && book.vector(2) == 3.0);
  book.start_guards();
  CHECK(book.strain_all < 0.0 && book.vector(6) == 0.0);
  const double xi[3] = {0, 0, 0}, xj[3] = {0, 0, 1.1}, xk[3] = {0, 0, 0.97};
  RodStrain s = rod_strain(book, xi, xj, 1.0, 0.05);
  CHECK_CLOSE(s.strain, 0.1, 1e-12, 0.0);
  CHECK(s.beyond && s.length == 1.1);
  s = rod_strain(book, xi, xk, 1.0, 0.05);
  CHECK(!s.beyond);
  CHECK_CLOSE(book.strain_local, 0.1, 1e-12, 0.0);    // the largest so far
  CHECK(!rod_strain(book, xi, xj, 1.0, 0.0).beyond);    // strain/max none
  const double xn[3] = {0, 0, NAN};
  CHECK(rod_strain(book, xi, xn, 1.0, 0.05).beyond);

  double v0[3] = {1, 0, 0}, v1[3] = {0, 3, 4}, v2[3] = {0, 0, 6};
  double *v[3] = {v0, v1, v2};
  const int mask[3] = {1, 1, 3};
  double speed = 0.0;
  CHECK(too_fast(v, mask, 1, 3, 4.5, speed) == 1 && speed == 5.0);
  CHECK(too_fast(v, mask, 2, 3, 4.5, speed) == 2 && speed == 6.0);
  CHECK(too_fast(v, mask, 1, 3, 0.0, speed) == -1);
  CHECK(too_fast(v, mask, 1, 3, 7.0, speed) == -1);

  std::vector<std::vector<double>> rows(3, std::vector<double>(REST_NVAL, 0.0));
  rows[0][REST_NEXT] = 2;
  rows[0][REST_LNEXT] = 1.5;
  rows[1][REST_NEXT] = 3;
  rows[1][REST_LNEXT] = 0.5;
  rows[2][REST_LNEXT] = 9.0;    // no next: not a rod
  double *rp[3] = {rows[0].data(), rows[1].data(), rows[2].data()};
  double lmax, lmin;
  rest_rod_range(rp, mask, 1, 3, lmax, lmin);
  CHECK(lmax == 1.5 && lmin == 0.5);
  rest_rod_range(rp, mask, 4, 3, lmax, lmin);
  CHECK(lmax == 0.0 && lmin == HUGE_VAL);

  int dim = -1;
  CHECK(bead_field("bead_axis", dim) == BeadField::AXIS && dim == 2);
  CHECK(bead_field("bead_length", dim) == BeadField::LENGTH && dim == 1);
  CHECK(bead_field("dt_stable", dim) == BeadField::DT_STABLE && dim == 1);
  CHECK(bead_field("radius", dim) == BeadField::NONE);
}

void test_loads()
{
  // slots with values of very different size: the order (prev + self) + next is kept
  double slots[LOAD_VALUES];
  for (int k = 0; k < 6; k++) {
    slots[k] = 1e16;
    slots[SLOT_VALUES + k] = 1.0;
    slots[2 * SLOT_VALUES + k] = -1e16;
  }
  double out[6];
  slot_sum(slots, out);
  CHECK(out[0] == (1e16 + 1.0) + -1e16 && out[5] == out[0]);
  double f0[3] = {1, 1, 1}, t0[3] = {0, 0, 0}, f1[3] = {0, 0, 0}, t1[3] = {0, 0, 0};
  double *f[2] = {f0, f1}, *t[2] = {t0, t1};
  double s1[LOAD_VALUES];
  for (int k = 0; k < LOAD_VALUES; k++) s1[k] = k;
  double *load[2] = {slots, s1};
  const int mask[2] = {2, 1};
  add_loads(load, mask, 1, 2, f, t);
  CHECK(f0[0] == 1.0 && t0[0] == 0.0);    // not in the group
  CHECK(f1[0] == (0.0 + 6.0) + 12.0 && t1[2] == (5.0 + 11.0) + 17.0);

  // three beads in a bent line: bead_loads of the middle one is bead_terms into the slots
  double x[3][3] = {{0, 0, 0}, {1e-4, 1e-5, 0}, {2e-4, 0, 0}}, vel[3][3] = {}, om[3][3] = {};
  double q[3][4];
  for (auto &qq : q) set_identity(qq);
  double rows[3][REST_NVAL] = {}, frame[3][6], slot[3][LOAD_VALUES];
  const double radius[3] = {5e-5, 5e-5, 5e-5};
  for (int b = 0; b < 3; b++) {
    rows[b][REST_E3X] = 1.0;
    rows[b][REST_ETAX + 2] = 1.0;
    if (b > 0) rows[b][REST_LPREV] = 1e-4;
    if (b < 2) {
      rows[b][REST_LNEXT] = 1e-4;
      rows[b][REST_DNEXT] = 1e-4;
    }
  }
  double *px[3], *pv[3], *po[3], *pq[3], *pr[3], *pf[3], *pl[3];
  for (int b = 0; b < 3; b++) {
    px[b] = x[b];
    pv[b] = vel[b];
    po[b] = om[b];
    pq[b] = q[b];
    pr[b] = rows[b];
    pf[b] = frame[b];
    pl[b] = slot[b];
  }
  const FiberArrays a{px, pv, po, pq, pr, radius, pf, pl};
  reset_loads(a, 3);
  CHECK(slot[2][LOAD_VALUES - 1] == 0.0 && frame[1][0] == 1.0 && frame[1][5] == 1.0);
  const FiberMaterial m{1e9, 4e8, 0.0, 1.0, 1.0, 1.0};
  double e[4] = {0, 0, 0, 0};
  bead_loads(m, a, 1, 0, 2, e);
  double fi[6] = {}, fh[6] = {}, fj[6] = {}, e2[4] = {0, 0, 0, 0};
  auto st = [&](int k) { return RodState{x[k], vel[k], om[k], q[k], frame[k], frame[k] + 3}; };
  const RodState si = st(1), sh = st(0), sj = st(2);
  const BeadRest rest{rows[1][REST_LPREV], rows[1][REST_LNEXT], rows[1][REST_DNEXT],
                      rows[1][REST_PHI0], &rows[1][REST_D0X]};
  bead_terms(m, rest, 1e-4, si, &sh, &sj, fi, fh, fj, e2);
  bool same = e[0] == e2[0] && e[1] == e2[1] && e[2] == e2[2] && e[3] == e2[3];
  for (int k = 0; k < 6; k++)
    same = same && slot[1][SLOT_VALUES * SLOT_SELF + k] == fi[k] &&
        slot[0][SLOT_VALUES * SLOT_FROM_NEXT + k] == fh[k] &&
        slot[2][SLOT_VALUES * SLOT_FROM_PREV + k] == fj[k];
  CHECK(same);
  CHECK(e[0] > 0.0 || e[1] > 0.0);

  // the probe's beads: owned beads of the group on a fiber
  rows[0][REST_NEXT] = 2;
  rows[1][REST_PREV] = 1;
  const int tag[3] = {1, 2, 3}, pmask[3] = {1, 1, 1};
  const double mass[3] = {1, 2, 3};
  StiffnessProbe p;
  const std::vector<int> dofs = probe_beads(p, 3, pmask, 1, pr, tag, px, pq, mass, radius);
  CHECK(dofs.size() == 2 && dofs[1] == 1 && p.tag[1] == 2 && p.mass[1] == 2.0 && p.x[0] == x[0]);
  std::vector<double> loads(12);
  probe_loads(pl, dofs, loads.data());
  double s[6];
  slot_sum(slot[1], s);
  CHECK(loads[6] == s[0] && loads[11] == s[5]);

  // turn_beads: only the group's beads turn
  double w0[3] = {0, 0, 1}, w1[3] = {0, 0, 1};
  double *w[2] = {w0, w1};
  double q0[4], q1[4], qr[4];
  set_identity(q0);
  set_identity(q1);
  set_identity(qr);
  double *qs[2] = {q0, q1};
  const int tmask[2] = {1, 2};
  turn_beads(qs, w, tmask, 1, 2, 0.1);
  richardson_turn(qr, w0, 0.1);
  CHECK(q0[0] == qr[0] && q0[3] == qr[3] && q1[0] == 1.0 && q1[3] == 0.0);
}

}    // namespace

int main()
{
  test_options();
  test_book();
  test_loads();
  return vf_test::finish("beadrod_book");
}
