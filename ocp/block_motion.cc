#include "lynxstack/ocp/block_motion.h"

#include <cmath>

namespace lynxstack::ocp {

Eigen::Vector3d TurntableBlockMotion::Position(double t_s) const {
  const double a = phi0_ + omega_ * (t_s - t_ref_);
  return {c_.x() + r_ * std::cos(a), c_.y() + r_ * std::sin(a), h_};
}

Eigen::Vector3d TurntableBlockMotion::Velocity(double t_s) const {
  const double a = phi0_ + omega_ * (t_s - t_ref_);
  return {-r_ * omega_ * std::sin(a), r_ * omega_ * std::cos(a), 0.0};
}

Eigen::Vector3d TurntableBlockMotion::Acceleration(double t_s) const {
  const double a = phi0_ + omega_ * (t_s - t_ref_);
  return {-r_ * omega_ * omega_ * std::cos(a), -r_ * omega_ * omega_ * std::sin(a), 0.0};
}

}  // namespace lynxstack::ocp
