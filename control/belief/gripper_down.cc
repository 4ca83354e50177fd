#include "lynxstack/control/belief/gripper_down.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "lynxstack/core/inverse_kinematics.h"

namespace lynxstack::control {

bool GripperDownOver(const LynxModel& model, const Eigen::Vector3d& p, const JointVector& q_ref,
                     JointVector* q) {
  const double heading = std::atan2(p.y(), p.x());
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear().col(2) = -Eigen::Vector3d::UnitZ();
  X.linear().col(0) = Eigen::Vector3d(std::cos(heading), std::sin(heading), 0.0);
  X.linear().col(1) = X.linear().col(2).cross(X.linear().col(0));
  X.translation() = p;
  IkOptions ik;
  ik.q_reference = q_ref;
  const IkResult r = SolveIk(model, X, ik);
  if (!r.exact()) return false;
  *q = r.solutions.front();
  return true;
}

bool GripperDownToward(const LynxModel& model, const Eigen::Vector3d& p, const JointVector& q_ref,
                       JointVector* q) {
  if (GripperDownOver(model, p, q_ref, q)) return true;
  const auto at = [&](double s, JointVector* out) {
    return GripperDownOver(model, Eigen::Vector3d(s * p.x(), s * p.y(), p.z()), q_ref, out);
  };
  double lo = 0.2, hi = 1.0;
  if (!at(lo, q)) return false;
  for (int i = 0; i < 8; ++i) {  // 0.8 / 2^8: 0.3 % of the distance
    const double mid = 0.5 * (lo + hi);
    JointVector q_mid;
    if (at(mid, &q_mid)) {
      lo = mid;
      *q = q_mid;
    } else {
      hi = mid;
    }
  }
  return true;
}

double GripperDownReachM(const LynxModel& model) {
  double reach = 0.0;
  for (double z = 0.04; z <= 0.30 + 1e-9; z += 0.01) {
    double lo = 0.0, hi = 1.0;  // m from the base axis; 2^-20 m after 20 halvings
    JointVector q;
    for (int i = 0; i < 20; ++i) {
      const double mid = 0.5 * (lo + hi);
      (GripperDownOver(model, Eigen::Vector3d(mid, 0.0, z), JointVector::Zero(), &q) ? lo : hi) =
          mid;
    }
    reach = std::max(reach, lo);
  }
  return reach;
}

}  // namespace lynxstack::control
