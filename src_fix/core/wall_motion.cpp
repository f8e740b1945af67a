// Rigid wall motion (wall_motion.h).
#include "wall_motion.h"

#include "vec3.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace vf {

WallMotion WallMotion::linear(const double v[3])
{
  for (int k = 0; k < 3; k++)
    if (!std::isfinite(v[k]))
      throw std::invalid_argument("move linear: the velocity must be finite, got component " +
                                  std::to_string(v[k]));
  WallMotion m;
  m.kind_ = LINEAR;
  copy3(v, m.vel_);
  return m;
}

WallMotion WallMotion::rotate(const double origin[3], const double axis[3], double period)
{
  for (int k = 0; k < 3; k++)
    if (!std::isfinite(origin[k]) || !std::isfinite(axis[k]))
      throw std::invalid_argument("move rotate: the origin and axis must be finite");
  double a[3];
  copy3(axis, a);
  if (!(normalize3(a) > 0.0))
    throw std::invalid_argument("move rotate: the axis must not be zero, got (0, 0, 0)");
  if (!(period > 0.0) || !std::isfinite(period))
    throw std::invalid_argument("move rotate: the period must be > 0, got " +
                                std::to_string(period));
  WallMotion m;
  m.kind_ = ROTATE;
  copy3(origin, m.org_);
  copy3(a, m.axis_);
  m.period_ = period;
  return m;
}

double WallMotion::angle(double t) const
{
  if (kind_ != ROTATE) return 0.0;
  return 2.0 * PI * (std::fmod(t, period_) / period_);
}

void WallMotion::rotation(double t, double R[3][3]) const
{
  // Rodrigues: R = cos q I + sin q [a]x + (1 - cos q) a a^T
  const double q = angle(t), c = std::cos(q), s = std::sin(q), C = 1.0 - c;
  const double *a = axis_;
  if (kind_ != ROTATE) {
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++) R[i][j] = i == j ? 1.0 : 0.0;
    return;
  }
  R[0][0] = c + C * a[0] * a[0];
  R[0][1] = C * a[0] * a[1] - s * a[2];
  R[0][2] = C * a[0] * a[2] + s * a[1];
  R[1][0] = C * a[1] * a[0] + s * a[2];
  R[1][1] = c + C * a[1] * a[1];
  R[1][2] = C * a[1] * a[2] - s * a[0];
  R[2][0] = C * a[2] * a[0] - s * a[1];
  R[2][1] = C * a[2] * a[1] + s * a[0];
  R[2][2] = c + C * a[2] * a[2];
}

void WallMotion::angular_velocity(double w[3]) const
{
  if (kind_ == ROTATE) scale3(2.0 * PI / period_, axis_, w);
  else w[0] = w[1] = w[2] = 0.0;
}

void WallMotion::displacement(double t, double d[3]) const
{
  if (kind_ == LINEAR) scale3(t, vel_, d);
  else d[0] = d[1] = d[2] = 0.0;
}

void WallMotion::to_world(double t, const double xb[3], double xw[3]) const
{
  if (kind_ == ROTATE) {
    double R[3][3], r[3], y[3];
    rotation(t, R);
    sub3(xb, org_, r);
    rotate_vector(R, r, y);
    add3(org_, y, xw);
  } else if (kind_ == LINEAR) {
    for (int k = 0; k < 3; k++) xw[k] = xb[k] + vel_[k] * t;
  } else {
    copy3(xb, xw);
  }
}

void WallMotion::to_body(double t, const double xw[3], double xb[3]) const
{
  if (kind_ == ROTATE) {
    double R[3][3], r[3], y[3];
    rotation(t, R);
    sub3(xw, org_, r);
    unrotate_vector(R, r, y);
    add3(org_, y, xb);
  } else if (kind_ == LINEAR) {
    for (int k = 0; k < 3; k++) xb[k] = xw[k] - vel_[k] * t;
  } else {
    copy3(xw, xb);
  }
}

void WallMotion::surface_velocity(const double xw[3], double v[3]) const
{
  if (kind_ == ROTATE) {
    double w[3], r[3];
    angular_velocity(w);
    sub3(xw, org_, r);
    cross3(w, r, v);
  } else {
    copy3(vel_, v);    // zero for NONE
  }
}

void rotate_vector(const double R[3][3], const double v[3], double out[3])
{
  const double x = R[0][0] * v[0] + R[0][1] * v[1] + R[0][2] * v[2];
  const double y = R[1][0] * v[0] + R[1][1] * v[1] + R[1][2] * v[2];
  const double z = R[2][0] * v[0] + R[2][1] * v[1] + R[2][2] * v[2];
  out[0] = x; out[1] = y; out[2] = z;
}

void unrotate_vector(const double R[3][3], const double v[3], double out[3])
{
  const double x = R[0][0] * v[0] + R[1][0] * v[1] + R[2][0] * v[2];
  const double y = R[0][1] * v[0] + R[1][1] * v[1] + R[2][1] * v[2];
  const double z = R[0][2] * v[0] + R[1][2] * v[1] + R[2][2] * v[2];
  out[0] = x; out[1] = y; out[2] = z;
}

}    // namespace vf
