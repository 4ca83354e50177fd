#include "lynxstack/control/skills/around_other_arm.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "lynxstack/control/motion/joint_path.h"

namespace lynxstack::control {

double MoveMeetsOtherArmS(const ArmMotion& arm, const ocp::ArmOccupancy* occupancy, double t_s) {
  if (occupancy == nullptr || arm.t_end_s() <= t_s) return std::numeric_limits<double>::infinity();
  return ocp::FirstArmContactS(
      arm.model(), *occupancy, t_s, arm.t_end_s(), [&arm](double t) { return arm.ReferenceQ(t); },
      0.0, arm.gripper_mm());
}

double GoRoundOtherArm(ArmMotion& arm, double t_s, const Eigen::Isometry3d& X_BE_target,
                       const AroundOtherArm& around) {
  if (around.planner == nullptr || around.occupancy == nullptr) return arm.t_end_s();
  if (!std::isfinite(MoveMeetsOtherArmS(arm, around.occupancy, t_s))) return arm.t_end_s();
  JointVector q0, qd0;
  arm.path().Sample(t_s, &q0, &qd0);
  const ocp::PointToPointResult r =
      around.planner->Plan(q0, qd0, t_s, X_BE_target, around.occupancy);
  if (!r.ok()) return arm.t_end_s();
  const JointPath path = JointPath::FromPlan(r.plan);
  // The planner has checked its plan at 5 ms with the fingers fully open;
  // checked again with them as they are (the same points, the pads
  // nearer in), then the columns decide. The held block itself is in the
  // columns' check, not in the other arm's: neither check holds it.
  const double t_end = r.plan.t_end_s();
  const double meets = ocp::FirstArmContactS(
      arm.model(), *around.occupancy, t_s, t_end,
      [&path](double t) {
        JointVector q, qd;
        path.Sample(t, &q, &qd);
        return q;
      },
      0.0, arm.gripper_mm());
  if (std::isfinite(meets)) return arm.t_end_s();
  const double start_clearance = PathClearance(arm.model(), JointPath::Hold(t_s, q0), t_s, t_s,
                                               around.columns, around.X_EC_held);
  const double required = std::min(around.margin_m, start_clearance - 1e-3);
  if (PathClearance(arm.model(), path, t_s, t_end, around.columns, around.X_EC_held) < required)
    return arm.t_end_s();
  arm.Follow(path);
  return t_end;
}

}  // namespace lynxstack::control
