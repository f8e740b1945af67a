// Rigid motion of a wall (fix wall/mesh keyword move): none, a translation at constant velocity
// or a rotation at constant rate about a fixed axis. The mesh is kept in the wall's body frame
// (its pose at time 0); the pose at time t maps body points to world points,
//   linear:  x_w = x_b + V t
//   rotate:  x_w = o + R(t) (x_b - o),  R(t) the turn by 2 pi t / T about the unit axis a
//            (right-hand rule),
// and a point of the wall at world position x moves with the surface velocity
//   linear:  V;   rotate:  Omega x (x - o),  Omega = 2 pi / T a.
// Engine-neutral: no LAMMPS header. Bad parameters throw std::invalid_argument.
#ifndef VF_WALL_MOTION_H
#define VF_WALL_MOTION_H

namespace vf {

class WallMotion {
 public:
  enum Kind { NONE, LINEAR, ROTATE };

  WallMotion() = default;
  // translation at velocity v (m/s)
  static WallMotion linear(const double v[3]);
  // rotation about the axis through `origin` along `axis` (any length > 0), one turn per
  // `period` seconds (> 0)
  static WallMotion rotate(const double origin[3], const double axis[3], double period);

  Kind kind() const { return kind_; }
  bool moving() const { return kind_ != NONE; }
  bool rotating() const { return kind_ == ROTATE; }

  // angle turned by time t (rad; rotate), reduced to one turn to keep its precision
  double angle(double t) const;
  // rotation R(t) of the body frame into the world frame (identity unless rotating)
  void rotation(double t, double R[3][3]) const;
  // angular velocity of the wall (zero unless rotating)
  void angular_velocity(double w[3]) const;
  // displacement of the body frame's points that do not turn (linear: V t; else 0)
  void displacement(double t, double d[3]) const;

  void to_world(double t, const double xb[3], double xw[3]) const;
  void to_body(double t, const double xw[3], double xb[3]) const;
  // surface velocity of the wall at the world point x
  void surface_velocity(const double xw[3], double v[3]) const;

  const double *velocity() const { return vel_; }
  const double *origin() const { return org_; }
  const double *axis() const { return axis_; }
  double period() const { return period_; }

 private:
  Kind kind_ = NONE;
  double vel_[3] = {0, 0, 0};
  double org_[3] = {0, 0, 0}, axis_[3] = {0, 0, 1}, period_ = 0.0;
};

// out = R v and out = R^T v
void rotate_vector(const double R[3][3], const double v[3], double out[3]);
void unrotate_vector(const double R[3][3], const double v[3], double out[3]);

}    // namespace vf

#endif
