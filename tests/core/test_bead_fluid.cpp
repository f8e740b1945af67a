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
  BeadFluidLoad load;
  // the sphere law (no fiber) and the Stokes rotational torque pi mu D^3 W
  bead_fluid_load(nullptr, torque_laws().get("stokes"), rho, mu, m, r, vrel, W, nullptr, 0.0, 0.0, load);
  double F[3], stiff = 0.0;
  const double Re = sphere_drag(rho, mu, D, vrel, F, &stiff);
  CHECK_REL(load.Re, Re, 1e-15);
  CHECK_REL(load.F[0], F[0], 1e-15);
  CHECK_REL(load.F[0], 3 * PI * mu * D * vrel[0] * (1 + 0.15 * std::pow(Re, 0.687)), 1e-12);
  CHECK_REL(load.tau_t, m / stiff, 1e-15);
  CHECK_REL(load.M[2], PI * mu * D * D * D * W[2], 1e-12);
  CHECK_REL(load.tau_r, 0.4 * m * r * r / (PI * mu * D * D * D), 1e-12);
  // no torque law: no torque, no rotational relaxation
  bead_fluid_load(nullptr, torque_laws().get("no"), rho, mu, m, r, vrel, W, nullptr, 0.0, 0.0, load);
  CHECK_ABS(load.M[2], 0.0, 0.0);
  CHECK(std::isinf(load.tau_r));
  // a fiber law gets the bead's tangent and lengths
  const double t[3] = {0.0, 1.0, 0.0};
  const DragLaw &paper = drag_laws().get("paper");
  bead_fluid_load(&paper, torque_laws().get("no"), rho, mu, m, r, vrel, W, t, 2e-5, 1e-3, load);
  double Fp[3];
  paper.force(rho, mu, D, 2e-5, 1e-3, vrel, t, Fp, &stiff);
  CHECK_REL(load.F[0], Fp[0], 1e-15);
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
  test_bead_terms();
  return vf_test::finish("test_bead_fluid");
}
