#include "finger_clearance.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "lynxstack/core/course_world.h"

namespace lynxstack::ocp {

double OpenFingerClearance(const GripperModel& gripper, double half_opening_m,
                           const Eigen::Vector2d& p_E, double psi, const Eigen::Vector2d& p_block) {
  // The neighbour's centre in the gripper's horizontal frame.
  const Eigen::Vector2d d = p_block - p_E;
  const double cx = std::cos(psi) * d.x() + std::sin(psi) * d.y();
  const double cy = -std::sin(psi) * d.x() + std::cos(psi) * d.y();
  const double x0 = half_opening_m, x1 = x0 + gripper.finger_thickness_m;
  const double half_width = gripper.finger_width_m / 2;
  const double radius = course::kBlockEdgeM / std::sqrt(2.0);
  double best = std::numeric_limits<double>::infinity();
  for (const double side : {1.0, -1.0}) {
    const double x = side * cx;  // the finger on this side at x in [x0, x1]
    const double dx = std::max({x0 - x, 0.0, x - x1});
    const double dy = std::max(std::abs(cy) - half_width, 0.0);
    best = std::min(best, std::hypot(dx, dy) - radius);
  }
  return best;
}

namespace internal {

double ClearanceToOthers(const GripperModel& gripper, double half_opening_m,
                         const Eigen::Vector3d& p_E, double psi,
                         const std::vector<const BlockMotion*>& others, double t_s) {
  constexpr double kTipBelowCentreM = 0.005;
  double best = std::numeric_limits<double>::infinity();
  for (const BlockMotion* other : others) {
    const Eigen::Vector3d c = other->Position(t_s);
    if (p_E.z() - kTipBelowCentreM > c.z() + course::kBlockEdgeM / 2 + 0.002) continue;
    best = std::min(best,
                    OpenFingerClearance(gripper, half_opening_m, p_E.head<2>(), psi, c.head<2>()));
  }
  return best;
}

}  // namespace internal
}  // namespace lynxstack::ocp
