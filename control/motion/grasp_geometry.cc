#include "lynxstack/control/motion/grasp_geometry.h"

#include <cmath>
#include <limits>

namespace lynxstack::control {

Eigen::Matrix3d StackingGripRotation(const Eigen::Vector3d& p_B_target) {
  Eigen::Vector3d z(p_B_target.x(), p_B_target.y(), 0.0);
  z.normalize();
  const Eigen::Vector3d y = Eigen::Vector3d::UnitZ();
  Eigen::Matrix3d R;
  R.col(0) = y.cross(z);
  R.col(1) = y;
  R.col(2) = z;
  return R;
}

double WhiteFaceHeading(const Eigen::Matrix3d& R_BC) {
  const Eigen::Vector3d w = R_BC.col(2);
  if (std::abs(w.z()) > 0.3) return std::numeric_limits<double>::quiet_NaN();
  return std::atan2(w.y(), w.x());
}

}  // namespace lynxstack::control
