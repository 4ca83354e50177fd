#include "lynxstack/estimators/turntable_model.h"

#include <cmath>

namespace lynxstack::estimators {

const BlockTrack* TurntableEstimate::Find(const std::string& name) const {
  for (const BlockTrack& t : tracks) {
    if (t.name == name) return &t;
  }
  return nullptr;
}

TurntableMotion TurntableEstimate::Motion(const BlockTrack& track) const {
  TurntableMotion m;
  m.center_m = center_m;
  m.omega_rad_per_s = omega_rad_per_s;
  m.radius_m = track.radius_m;
  m.phase_at_ref_rad = track.phase_rad;
  m.yaw_at_ref_rad = track.yaw_rad;
  m.height_m = height_m;
  m.t_ref_s = t_ref_s;
  return m;
}

Eigen::Vector3d TurntableEstimate::Position(const BlockTrack& track, double t_s) const {
  return Motion(track).Position(t_s);
}

double TurntableEstimate::Yaw(const BlockTrack& track, double t_s) const {
  const double y = std::fmod(Motion(track).Yaw(t_s), M_PI / 2);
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
