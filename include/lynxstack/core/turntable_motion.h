#pragma once

// A block riding the turntable, the one model of it that the estimators
// (in the world frame) and the planners (in a robot's base frame) share:
// the table turns at omega (rad/s, positive counter-clockwise seen from
// above) about a vertical axis through c; the block's centre, at radius r
// and height h, has phase phi0 and yaw psi0 at t_ref:
//   phi(t) = phi0 + omega (t - t_ref)
//   p(t)   = (c_x + r cos phi(t), c_y + r sin phi(t), h)
//   yaw(t) = psi0 + omega (t - t_ref)        (not wrapped)

#include <Eigen/Core>

namespace lynxstack {

struct TurntableMotion {
  Eigen::Vector2d center_m = Eigen::Vector2d::Zero();
  double omega_rad_per_s = 0.0;
  double radius_m = 0.0;
  double phase_at_ref_rad = 0.0;
  double yaw_at_ref_rad = 0.0;
  double height_m = 0.0;
  double t_ref_s = 0.0;

  Eigen::Vector3d Position(double t_s) const;
  Eigen::Vector3d Velocity(double t_s) const;
  Eigen::Vector3d Acceleration(double t_s) const;
  double Yaw(double t_s) const { return yaw_at_ref_rad + omega_rad_per_s * (t_s - t_ref_s); }
};

}  // namespace lynxstack
