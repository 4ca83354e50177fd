#pragma once

// A block's predicted motion, as a function of time, in one robot's base
// frame: what an interception problem aims at. The planner takes this, not
// a constant, so the estimator's prediction (or any other) plugs in.

#include <Eigen/Core>

namespace lynxstack::ocp {

class BlockMotion {
 public:
  virtual ~BlockMotion() = default;
  // Centre position (m), velocity (m/s), acceleration (m/s^2) at time t (s).
  virtual Eigen::Vector3d Position(double t_s) const = 0;
  virtual Eigen::Vector3d Velocity(double t_s) const = 0;
  virtual Eigen::Vector3d Acceleration(double t_s) const = 0;
  // Heading of one of its horizontal face normals (rad; modulo pi/2 is what
  // matters) and its rate (rad/s).
  virtual double Yaw(double t_s) const = 0;
  virtual double YawRate(double t_s) const = 0;
  virtual double YawAcceleration(double t_s) const = 0;
};

// A block riding a turntable: centre c (base frame), rate omega (rad/s
// about +z), the block at radius r and phase phi0, yaw psi0 at t_ref, its
// centre at height h.
class TurntableBlockMotion final : public BlockMotion {
 public:
  TurntableBlockMotion(const Eigen::Vector2d& center_B, double omega_rad_per_s, double radius_m,
                       double phase_at_ref_rad, double yaw_at_ref_rad, double height_m,
                       double t_ref_s)
      : c_(center_B),
        omega_(omega_rad_per_s),
        r_(radius_m),
        phi0_(phase_at_ref_rad),
        psi0_(yaw_at_ref_rad),
        h_(height_m),
        t_ref_(t_ref_s) {}

  Eigen::Vector3d Position(double t_s) const override;
  Eigen::Vector3d Velocity(double t_s) const override;
  Eigen::Vector3d Acceleration(double t_s) const override;
  double Yaw(double t_s) const override { return psi0_ + omega_ * (t_s - t_ref_); }
  double YawRate(double) const override { return omega_; }
  double YawAcceleration(double) const override { return 0.0; }

 private:
  Eigen::Vector2d c_;
  double omega_, r_, phi0_, psi0_, h_, t_ref_;
};

}  // namespace lynxstack::ocp
