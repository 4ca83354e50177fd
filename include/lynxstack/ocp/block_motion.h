#pragma once

// A block's predicted motion, as a function of time, in one robot's base
// frame: what an interception problem aims at. The planner takes this, not
// a constant, so the estimator's prediction (or any other) plugs in.

#include <Eigen/Core>

#include "lynxstack/core/turntable_motion.h"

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

// A block riding a turntable (core/turntable_motion.h), in the robot's
// base frame.
class TurntableBlockMotion final : public BlockMotion {
 public:
  explicit TurntableBlockMotion(const TurntableMotion& motion_B) : m_(motion_B) {}

  Eigen::Vector3d Position(double t_s) const override { return m_.Position(t_s); }
  Eigen::Vector3d Velocity(double t_s) const override { return m_.Velocity(t_s); }
  Eigen::Vector3d Acceleration(double t_s) const override { return m_.Acceleration(t_s); }
  double Yaw(double t_s) const override { return m_.Yaw(t_s); }
  double YawRate(double) const override { return m_.omega_rad_per_s; }
  double YawAcceleration(double) const override { return 0.0; }
  const TurntableMotion& motion() const { return m_; }

 private:
  TurntableMotion m_;
};

}  // namespace lynxstack::ocp
