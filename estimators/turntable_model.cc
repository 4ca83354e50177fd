#include "lynxstack/estimators/turntable_model.h"

#include <cmath>

namespace lynxstack::estimators {

const BlockTrack* TurntableEstimate::Find(const std::string& name) const {
  for (const BlockTrack& t : tracks) {
    if (t.name == name) return &t;
  }
  return nullptr;
}

Eigen::Vector3d TurntableEstimate::Position(const BlockTrack& track, double t_s) const {
  const double a = track.phase_rad + omega_rad_per_s * (t_s - t_ref_s);
  return {center_m.x() + track.radius_m * std::cos(a), center_m.y() + track.radius_m * std::sin(a),
          height_m};
}

double TurntableEstimate::Yaw(const BlockTrack& track, double t_s) const {
  const double y = std::fmod(track.yaw_rad + omega_rad_per_s * (t_s - t_ref_s), M_PI / 2);
  return y < 0 ? y + M_PI / 2 : y;
}

double CubeYaw(const Eigen::Matrix3d& R_WB) {
  int best = 0;
  for (int i = 1; i < 3; ++i) {
    if (R_WB.col(i).head<2>().norm() > R_WB.col(best).head<2>().norm()) best = i;
  }
  const double yaw = std::fmod(std::atan2(R_WB(1, best), R_WB(0, best)), M_PI / 2);
  return yaw < 0 ? yaw + M_PI / 2 : yaw;
}

double WrapQuarterTurn(double angle_rad) {
  const double q = M_PI / 2;
  return angle_rad - q * std::floor(angle_rad / q + 0.5);
}

}  // namespace lynxstack::estimators
