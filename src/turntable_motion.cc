#include "lynxstack/core/turntable_motion.h"

#include <cmath>

namespace lynxstack {

Eigen::Vector3d TurntableMotion::Position(double t_s) const {
  const double a = phase_at_ref_rad + omega_rad_per_s * (t_s - t_ref_s);
  return {center_m.x() + radius_m * std::cos(a), center_m.y() + radius_m * std::sin(a), height_m};
}

Eigen::Vector3d TurntableMotion::Velocity(double t_s) const {
  const double a = phase_at_ref_rad + omega_rad_per_s * (t_s - t_ref_s);
  return {-radius_m * omega_rad_per_s * std::sin(a), radius_m * omega_rad_per_s * std::cos(a), 0.0};
}

Eigen::Vector3d TurntableMotion::Acceleration(double t_s) const {
  const double a = phase_at_ref_rad + omega_rad_per_s * (t_s - t_ref_s);
  return {-radius_m * omega_rad_per_s * omega_rad_per_s * std::cos(a),
          -radius_m * omega_rad_per_s * omega_rad_per_s * std::sin(a), 0.0};
}

}  // namespace lynxstack
