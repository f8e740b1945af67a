// Core unit tests of the carried bead orientation (src_fix/core/orientation.*):
//  - a bead at rest keeps its orientation (1e-15), every step returns a unit quaternion (1e-14);
//  - the turn has the right sense: about z, the body x axis moves towards +y;
//  - one step against the exact rotation exp(omega dt) q: the error falls 8x when dt halves
//    (local error O(dt^3), second order: the Richardson extrapolation of first-order steps), to
//    within 6x-10x at omega dt = 0.02 and 0.01;
//  - steady spin over a quarter turn in 200 steps: 1e-5 of the exact orientation (global O(dt^2)).
#include "check.h"
#include "orientation.h"
#include "vec3.h"

#include <cmath>

using namespace vf;

namespace {

double qdist(const double a[4], const double b[4])
{
  double s = 0.0;
  for (int k = 0; k < 4; k++) s += (a[k] - b[k]) * (a[k] - b[k]);
  return std::sqrt(s);
}

void random_unit(double q[4])
{
  double n = 0.0;
  for (int k = 0; k < 4; k++) {
    q[k] = vf_test::uniform(-1.0, 1.0);
    n += q[k] * q[k];
  }
  for (int k = 0; k < 4; k++) q[k] /= std::sqrt(n);
}

double step_error(const double q0[4], const double w[3], double dt)
{
  double q[4] = {q0[0], q0[1], q0[2], q0[3]}, exact[4];
  richardson_turn(q, w, dt);
  const double th[3] = {w[0] * dt, w[1] * dt, w[2] * dt};
  quat_turn(th, q0, exact);
  return qdist(q, exact);
}

}    // namespace

int main()
{
  for (int trial = 0; trial < 20; trial++) {
    double q0[4], q[4], w[3];
    random_unit(q0);
    for (int k = 0; k < 4; k++) q[k] = q0[k];
    const double zero[3] = {0.0, 0.0, 0.0};
    richardson_turn(q, zero, 1e-3);
    CHECK_ABS(qdist(q, q0), 0.0, 1e-15);

    for (int d = 0; d < 3; d++) w[d] = vf_test::uniform(-1.0, 1.0);
    const double wn = len3(w);
    for (int k = 0; k < 4; k++) q[k] = q0[k];
    richardson_turn(q, w, 0.3 / wn);
    CHECK_ABS(std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]), 1.0, 1e-14);

    const double e1 = step_error(q0, w, 0.02 / wn), e2 = step_error(q0, w, 0.01 / wn);
    CHECK(e1 / e2 > 6.0 && e1 / e2 < 10.0);
  }

  {    // sense of the turn
    double q[4] = {1.0, 0.0, 0.0, 0.0}, x[3] = {1.0, 0.0, 0.0}, xs[3];
    const double w[3] = {0.0, 0.0, 1.0};
    richardson_turn(q, w, 0.1);
    quat_rotate(q, x, xs);
    CHECK(xs[1] > 0.09 && xs[1] < 0.11);
  }

  {    // steady spin: a quarter turn in 200 steps
    double q0[4], q[4], exact[4];
    random_unit(q0);
    for (int k = 0; k < 4; k++) q[k] = q0[k];
    const double w[3] = {0.3, -0.5, 0.8};
    const double T = 0.5 * M_PI / len3(w), dt = T / 200;
    for (int s = 0; s < 200; s++) richardson_turn(q, w, dt);
    const double th[3] = {w[0] * T, w[1] * T, w[2] * T};
    quat_turn(th, q0, exact);
    CHECK_ABS(qdist(q, exact), 0.0, 1e-5);
  }
  return vf_test::finish("test_orientation");
}
