// Core unit tests of the rigid wall motion (src_fix/core/wall_motion.*), against closed forms:
//  - linear: x_w = x_b + V t, surface velocity V, displacement V t (1e-15);
//  - rotate about z through an origin: the pose (x, y) -> o + (r cos(q0 + q), r sin(q0 + q)) with
//    q = 2 pi t / T, R(t) orthonormal with det 1, R(T) = I, the surface velocity
//    Omega x (x - o) = omega r tangential, and d x_w / dt of a body point (central differences)
//    equal to the surface velocity there (1e-7) for an oblique axis;
//  - frame transforms: to_body(to_world(x)) = x and R^T R v = v (1e-14), angle reduced to one turn;
//  - no motion: the identity, bit for bit; linear with V = 0 too (x - 0 t = x);
//  - errors: zero axis, non-positive or non-finite period.
#include "check.h"
#include "vec3.h"
#include "wall_motion.h"

#include <cmath>
#include <stdexcept>
#include <string>

using namespace vf;
using vf_test::uniform;

namespace {

void test_linear()
{
  const double V[3] = {1.5, -2.0, 0.25};
  const WallMotion m = WallMotion::linear(V);
  CHECK(m.moving() && !m.rotating());
  const double t = 3e-4, xb[3] = {1e-3, 2e-3, -4e-3};
  double xw[3], back[3], v[3], d[3];
  m.to_world(t, xb, xw);
  for (int k = 0; k < 3; k++) CHECK_CLOSE(xw[k], xb[k] + V[k] * t, 1e-15, 1e-3);
  m.to_body(t, xw, back);
  for (int k = 0; k < 3; k++) CHECK_CLOSE(back[k], xb[k], 1e-15, 1e-3);
  m.surface_velocity(xw, v);
  m.displacement(t, d);
  for (int k = 0; k < 3; k++) {
    CHECK(v[k] == V[k]);
    CHECK_CLOSE(d[k], V[k] * t, 1e-15, 1e-6);
  }
  double w[3], R[3][3];
  m.angular_velocity(w);
  m.rotation(t, R);
  CHECK(w[0] == 0.0 && w[1] == 0.0 && w[2] == 0.0);
  CHECK(R[0][0] == 1.0 && R[1][1] == 1.0 && R[2][2] == 1.0 && R[0][1] == 0.0 && R[2][0] == 0.0);
  // V = 0: the transforms are the identity bit for bit
  const double zero[3] = {0, 0, 0};
  const WallMotion still = WallMotion::linear(zero);
  for (int n = 0; n < 20; n++) {
    const double x[3] = {uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)};
    double y[3], z[3];
    still.to_body(uniform(0, 10), x, y);
    still.to_world(uniform(0, 10), y, z);
    for (int k = 0; k < 3; k++) CHECK(y[k] == x[k] && z[k] == x[k]);
  }
}

void test_rotate_z()
{
  const double o[3] = {1e-3, -2e-3, 5e-3}, a[3] = {0, 0, 2.0}, T = 0.01;
  const WallMotion m = WallMotion::rotate(o, a, T);
  CHECK(m.rotating());
  CHECK_CLOSE(m.axis()[2], 1.0, 1e-15, 1.0);    // normalised
  const double r = 3e-3, q0 = 0.4, zb = 7e-3;
  const double xb[3] = {o[0] + r * std::cos(q0), o[1] + r * std::sin(q0), zb};
  for (double t : {0.0, 1e-4, 2.5e-3, 7.3e-3, 0.0123, 1.0 + 3e-4}) {
    const double q = 2.0 * PI * t / T;
    double xw[3], back[3];
    m.to_world(t, xb, xw);
    CHECK_CLOSE(xw[0], o[0] + r * std::cos(q0 + q), 1e-12, 1e-3);
    CHECK_CLOSE(xw[1], o[1] + r * std::sin(q0 + q), 1e-12, 1e-3);
    CHECK_CLOSE(xw[2], zb, 1e-15, 1e-3);
    m.to_body(t, xw, back);
    for (int k = 0; k < 3; k++) CHECK_CLOSE(back[k], xb[k], 1e-13, 1e-3);
    // surface velocity: omega r along the tangent (-sin, cos)
    double v[3];
    m.surface_velocity(xw, v);
    const double om = 2.0 * PI / T;
    CHECK_CLOSE(v[0], -om * r * std::sin(q0 + q), 1e-12, om * r);
    CHECK_CLOSE(v[1], om * r * std::cos(q0 + q), 1e-12, om * r);
    CHECK_ABS(v[2], 0.0, 1e-15);
  }
  // one whole period: back to the start pose; the angle is reduced to one turn
  double R[3][3];
  m.rotation(T * 37.0, R);
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) CHECK_ABS(R[i][j], i == j ? 1.0 : 0.0, 1e-12);
  CHECK(m.angle(2.5 * T) >= 0.0 && m.angle(2.5 * T) < 2.0 * PI);
  CHECK_CLOSE(m.angle(2.5 * T), PI, 1e-12, 1.0);
  double w[3];
  m.angular_velocity(w);
  CHECK_CLOSE(w[2], 2.0 * PI / T, 1e-15, 1.0);
}

void test_rotate_oblique()
{
  const double o[3] = {uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)};
  const double a[3] = {uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)};
  const double T = 0.37;
  const WallMotion m = WallMotion::rotate(o, a, T);
  for (int n = 0; n < 10; n++) {
    const double t = uniform(0, 3);
    double R[3][3];
    m.rotation(t, R);
    // orthonormal, det 1
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++) {
        double s = 0.0;
        for (int k = 0; k < 3; k++) s += R[k][i] * R[k][j];
        CHECK_ABS(s, i == j ? 1.0 : 0.0, 1e-14);
      }
    double c0[3], c1[3], c2[3], cr[3];
    for (int k = 0; k < 3; k++) { c0[k] = R[k][0]; c1[k] = R[k][1]; c2[k] = R[k][2]; }
    cross3(c0, c1, cr);
    CHECK_CLOSE(dot3(cr, c2), 1.0, 1e-14, 1.0);
    // the axis does not turn
    double ax[3];
    rotate_vector(R, m.axis(), ax);
    for (int k = 0; k < 3; k++) CHECK_ABS(ax[k], m.axis()[k], 1e-14);
    // round trips
    const double xb[3] = {uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)};
    double xw[3], back[3], v[3], rv[3], vb[3];
    m.to_world(t, xb, xw);
    m.to_body(t, xw, back);
    for (int k = 0; k < 3; k++) CHECK_ABS(back[k], xb[k], 1e-14);
    rotate_vector(R, xb, rv);
    unrotate_vector(R, rv, vb);
    for (int k = 0; k < 3; k++) CHECK_ABS(vb[k], xb[k], 1e-14);
    // a body point moves with the surface velocity (central differences of the pose)
    const double h = 1e-6;
    double xp[3], xm[3];
    m.to_world(t + h, xb, xp);
    m.to_world(t - h, xb, xm);
    m.surface_velocity(xw, v);
    for (int k = 0; k < 3; k++) CHECK_CLOSE((xp[k] - xm[k]) / (2 * h), v[k], 1e-7, len3(v));
  }
}

void test_none_and_errors()
{
  const WallMotion still;
  CHECK(!still.moving());
  const double x[3] = {0.1, 0.2, 0.3};
  double y[3], v[3];
  still.to_world(5.0, x, y);
  for (int k = 0; k < 3; k++) CHECK(y[k] == x[k]);
  still.surface_velocity(x, v);
  CHECK(v[0] == 0.0 && v[1] == 0.0 && v[2] == 0.0);

  auto throws = [](auto f, const std::string &word) {
    try {
      f();
    } catch (std::invalid_argument &e) {
      return std::string(e.what()).find(word) != std::string::npos;
    }
    return false;
  };
  const double o[3] = {0, 0, 0}, zero[3] = {0, 0, 0}, a[3] = {0, 1, 0};
  CHECK(throws([&] { WallMotion::rotate(o, zero, 1.0); }, "axis"));
  CHECK(throws([&] { WallMotion::rotate(o, a, 0.0); }, "period"));
  CHECK(throws([&] { WallMotion::rotate(o, a, -2.0); }, "period"));
  CHECK(throws([&] { WallMotion::rotate(o, a, INFINITY); }, "period"));
  const double bad[3] = {NAN, 0, 0};
  CHECK(throws([&] { WallMotion::linear(bad); }, "velocity"));
}

}    // namespace

int main()
{
  test_linear();
  test_rotate_z();
  test_rotate_oblique();
  test_none_and_errors();
  return vf_test::finish("test_wall_motion");
}
