// Core unit test of bead_fluid.h (the gas at a bead, its loads and relaxation times) and
// fiber_terms.h (the loads one bead computes), the pieces the LAMMPS and LIGGGHTS adapters share.
#include "bead_fluid.h"
#include "beadrod.h"
#include "check.h"
#include "fiber_terms.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

using namespace vf;

namespace {

void put_be(std::ofstream &out, double v)
{
  uint64_t w;
  std::memcpy(&w, &v, 8);
  for (int b = 7; b >= 0; b--) out.put((char) ((w >> (8 * b)) & 0xff));
}

// a 2 x 2 x 2 grid on the unit cube with u = (1, 0, 0), density 1.2 and viscosity 2e-5
FieldGrid uniform_grid()
{
  const std::string path = "core_test_bead_fluid.vtk";
  {
    std::ofstream out(path, std::ios::binary);
    out << "# vtk DataFile Version 3.0\nbead fluid test\nBINARY\nDATASET STRUCTURED_POINTS\n"
        << "DIMENSIONS 2 2 2\nORIGIN 0 0 0\nSPACING 1 1 1\nPOINT_DATA 8\nVECTORS velocity double\n";
    for (int p = 0; p < 8; p++) {
      put_be(out, 1.0);
      put_be(out, 0.0);
      put_be(out, 0.0);
    }
    out << "\nSCALARS density double 1\nLOOKUP_TABLE default\n";
    for (int p = 0; p < 8; p++) put_be(out, 1.2);
    out << "\nSCALARS viscosity double 1\nLOOKUP_TABLE default\n";
    for (int p = 0; p < 8; p++) put_be(out, 2e-5);
    out << "\n";
  }
  FieldGrid g;
  g.read_vtk(path);
  std::remove(path.c_str());
  return g;
}

void test_gas_at()
{
  const FieldGrid g = uniform_grid();
  FieldSample s;
  bool inside = false;
  const double in[3] = {0.5, 0.5, 0.5}, out[3] = {2.0, 0.5, -1.0};
  CHECK(gas_at(g, in, Outside::ERROR, s, inside) == GasAt::FLUID);
  CHECK(inside);
  CHECK_REL(s.u[0], 1.0, 1e-15);
  CHECK(gas_at(g, out, Outside::ERROR, s, inside) == GasAt::ERROR);
  CHECK(!inside);
  CHECK(gas_at(g, out, Outside::FREE, s, inside) == GasAt::FREE);
  // still gas: at rest, with the density and viscosity of the nearest point of the box
  CHECK(gas_at(g, out, Outside::STILL, s, inside) == GasAt::STILL);
  CHECK_ABS(s.u[0], 0.0, 0.0);
  CHECK_ABS(s.omega[1], 0.0, 0.0);
  CHECK_REL(s.rho, 1.2, 1e-15);
  CHECK_REL(s.mu, 2e-5, 1e-15);
}

void test_bead_fluid_load()
{
  const double rho = 1.2, mu = 2e-5, r = 1e-5, D = 2 * r, m = 1e-11;
  const double vrel[3] = {1e-3, 0.0, 0.0}, W[3] = {0.0, 0.0, 10.0};
  // the sphere law (no fiber) and the Stokes rotational torque pi mu D^3 W
  double FL[3] = {0, 0, 0}, ML[3] = {0, 0, 0};
  BeadFluidRates load = bead_fluid_load(nullptr, torque_laws().get("stokes"), rho, mu, m, r, vrel,
                                        W, nullptr, 0.0, 0.0, FL, ML);
  double F[3] = {0, 0, 0}, stiff = 0.0;
  const double Re = sphere_drag(rho, mu, D, vrel, F, &stiff);
  CHECK_REL(load.Re, Re, 1e-15);
  CHECK_REL(FL[0], F[0], 1e-15);
  CHECK_REL(FL[0], 3 * PI * mu * D * vrel[0] * (1 + 0.15 * std::pow(Re, 0.687)), 1e-12);
  CHECK_REL(load.tau_t, m / stiff, 1e-15);
  CHECK_REL(ML[2], PI * mu * D * D * D * W[2], 1e-12);
  CHECK_REL(load.tau_r, 0.4 * m * r * r / (PI * mu * D * D * D), 1e-12);
  // the loads add to what the arrays hold
  const double F0[3] = {1.0, 2.0, 3.0}, M0a[3] = {-1.0, 0.5, 0.25};
  double FA[3] = {F0[0], F0[1], F0[2]}, MA[3] = {M0a[0], M0a[1], M0a[2]};
  bead_fluid_load(nullptr, torque_laws().get("stokes"), rho, mu, m, r, vrel, W, nullptr, 0.0,
                  0.0, FA, MA);
  for (int d = 0; d < 3; d++) {
    CHECK(FA[d] == F0[d] + FL[d]);
    CHECK(MA[d] == M0a[d] + ML[d]);
  }
  // no torque law: no torque, no rotational relaxation
  double M0[3] = {0, 0, 0};
  F[0] = F[1] = F[2] = 0.0;
  load = bead_fluid_load(nullptr, torque_laws().get("no"), rho, mu, m, r, vrel, W, nullptr, 0.0,
                         0.0, F, M0);
  CHECK_ABS(M0[2], 0.0, 0.0);
  CHECK(std::isinf(load.tau_r));
  // a fiber law gets the bead's tangent and lengths
  const double t[3] = {0.0, 1.0, 0.0};
  const DragLaw &paper = drag_laws().get("paper");
  double FP[3] = {0, 0, 0}, Fp[3] = {0, 0, 0};
  bead_fluid_load(&paper, torque_laws().get("no"), rho, mu, m, r, vrel, W, t, 2e-5, 1e-3, FP, M0);
  paper.force(rho, mu, D, 2e-5, 1e-3, vrel, t, Fp, &stiff);
  CHECK_REL(FP[0], Fp[0], 1e-15);
}

// the fiber length of a bead, the time-step refusal and the tallies with their range records
void test_fix_bookkeeping()
{
  const DragLaw &stokes = drag_laws().get("stokes"), &paper = drag_laws().get("paper");
  const std::vector<double> lengths{0.0, 1e-3};
  double Lf = -1.0;
  CHECK(fiber_length_ok(stokes, -1.0, 1, lengths, 2e-5, Lf) && Lf == 1e-3);
  CHECK(fiber_length_ok(stokes, 5e-4, 3, lengths, 2e-5, Lf) && Lf == 5e-4);
  CHECK(fiber_length_error(stokes, 5e-4, 3, lengths, 2e-5, 7).empty());
  CHECK(!fiber_length_ok(stokes, -1.0, 0, lengths, 2e-5, Lf));
  const std::string none = fiber_length_error(stokes, -1.0, 0, lengths, 2e-5, 7);
  CHECK(none.find("Fix cfd/drag: bead 7 carries a rod but its fiber (molecule 0) had no length") == 0);
  CHECK(!fiber_length_ok(stokes, -1.0, 9, lengths, 2e-5, Lf));
  CHECK(!fiber_length_ok(stokes, 3e-5, 1, lengths, 2e-5, Lf));
  const std::string shortf = fiber_length_error(stokes, 3e-5, 1, lengths, 2e-5, 7);
  CHECK(shortf == "Fix cfd/drag drag stokes needs a fiber length L_f > 2 D: bead 7 has L_f = "
                  "3e-05 m, D = 2e-05 m (check keyword length)");
  CHECK(fiber_length_ok(paper, 3e-5, 1, lengths, 2e-5, Lf));    // not slender

  BeadFluidRates r{20.0, 2e-6, 5e-6};
  CHECK(drag_step_ok(1e-6, r) && drag_step_error(1e-6, r, 3, 1e-11, 2e-5, 10).empty());
  CHECK(drag_step_ok(2e-6, r) && !drag_step_ok(2.0000001e-6, r));    // dt = tau is allowed
  const std::string slow = drag_step_error(3e-6, r, 3, 1e-11, 2e-5, 10);
  CHECK(slow.find("Fix cfd/drag: time step 3e-06 s exceeds the translational drag relaxation "
                  "time 2e-06 s of bead 3 (mass 1e-11 kg, D 2e-05 m, Re_p 20) at step 10") == 0);
  r.tau_r = 1e-6;
  CHECK(drag_step_error(3e-6, r, 3, 1e-11, 2e-5, 10).find("rotational") != std::string::npos);

  FluidTally tally;
  double key[2];
  tally.range_keys(key);
  CHECK(key[0] == -1.0 && std::isinf(key[1]) && key[1] < 0.0);    // no bead out of range
  const double F[3] = {1.0, 2.0, 3.0}, M[3] = {0.5, 0.0, -0.5};
  tally.add(paper, F, M, BeadFluidRates{20.0, 2e-6, 5e-6}, 1.0, 4.0);
  tally.add(paper, F, M, BeadFluidRates{2e3, 1e-6, 5e-6}, 2.0, 4.0);    // above 1e3
  tally.add(paper, F, M, BeadFluidRates{5e3, 3e-6, 5e-6}, 3.0, 4.0);    // the worst above
  tally.add(paper, F, M, BeadFluidRates{5e-4, 3e-6, 5e-6}, 4.0, 4.0);   // below 1e-3
  tally.add(stokes, F, M, BeadFluidRates{0.0, 3e-6, 5e-6}, 5.0, 4.0);   // at rest: in range
  CHECK(tally.total[0] == 5.0 && tally.total[5] == -2.5);
  CHECK(tally.total[6] == 5e3 && tally.total[7] == 1e-6);
  CHECK(tally.hi[0] == 5e3 && tally.hi[1] == 3.0 && tally.hi[2] == 0.0 && tally.hi[3] == 4.0);
  CHECK(tally.lo[0] == 5e-4 && tally.lo[1] == 4.0);
  tally.range_keys(key);
  CHECK(key[0] == 5e3 && key[1] == -5e-4);
  CHECK(range_warning(tally.hi, true) ==
        "Fix cfd/drag: bead 3 has Re_p = 5000 at step 4, above the range 0.001 <= Re_p <= 1000 "
        "of drag law paper: the law is extrapolated (warned once)");
  tally.start_step();
  CHECK(tally.total[0] == 0.0 && std::isinf(tally.total[7]) && tally.hi[0] == 5e3);
  tally.range_checked();
  tally.range_keys(key);
  CHECK(key[0] == -1.0);
}

// a straight chain a - b - c at rest; c moved out along the chain by dl: the axial spring of
// b's rod to c (k dl, energy k dl^2 / 2) and the triplet at b, whose offset
// w = r_b - (r_a + r_c) / 2 = -dl / 2 pulls c back by k_b dl / 4
void test_bead_terms()
{
  const double l = 2e-5, D = 2e-5, dl = 1e-9;
  double xa[3] = {0, 0, 0}, xb[3] = {l, 0, 0}, xc[3] = {2 * l + dl, 0, 0};
  const double zero[3] = {0, 0, 0}, q[4] = {1, 0, 0, 0}, axis[3] = {1, 0, 0}, normal[3] = {0, 0, 1};
  const RodState a{xa, zero, zero, q, axis, normal}, b{xb, zero, zero, q, axis, normal},
      c{xc, zero, zero, q, axis, normal};
  const FiberMaterial mat{8e9, 4e9, 0.0, 1.0, 1.0, 1.0};
  const double d0[3] = {0, 0, 0};
  const BeadRest rest{l, l, D, 0.0, d0};
  double fa[6] = {0}, fb[6] = {0}, fc[6] = {0}, e[4] = {0, 0, 0, 0};
  bead_terms(mat, rest, D, b, &a, &c, fb, fa, fc, e);
  const double k = axial_stiffness(8e9, D, l), kb = bending_stiffness(8e9, D, l, l);
  CHECK_REL(fc[0], -(k + 0.25 * kb) * dl, 1e-6);
  CHECK_REL(e[0], 0.5 * k * dl * dl, 1e-6);
  CHECK_REL(e[1], 0.5 * kb * 0.25 * dl * dl, 1e-6);
  CHECK_CLOSE(fa[0] + fb[0] + fc[0], 0.0, 1e-12, k * dl);    // momentum
  // the end bead a computes its rod to b only (no triplet): nothing stretched there
  double ga[6] = {0}, gb[6] = {0}, e2[4] = {0, 0, 0, 0};
  const BeadRest end{0.0, l, D, 0.0, d0};
  bead_terms(mat, end, D, a, nullptr, &b, ga, nullptr, gb, e2);
  CHECK_ABS(ga[0], 0.0, 1e-12 * k * dl);
  CHECK_ABS(e2[0] + e2[1] + e2[2] + e2[3], 0.0, 1e-15 * alignment_stiffness(8e9, D, l));    // round-off
}

}    // namespace

int main()
{
  test_gas_at();
  test_bead_fluid_load();
  test_fix_bookkeeping();
  test_bead_terms();
  return vf_test::finish("test_bead_fluid");
}
