#include "lynxstack/control/policies/pick_clearance.h"

#include <cmath>

#include "lynxstack/core/course_world.h"
#include "lynxstack/core/inverse_kinematics.h"
#include "lynxstack/ocp/finger_clearance.h"

namespace lynxstack::control {

std::vector<Column> Obstacles(const BlockMemory& memory, const std::string& except) {
  std::vector<Column> columns;
  for (const RememberedBlock& b : memory.blocks()) {
    if (b.name == except || b.place == BlockPlace::kHeld || b.place == BlockPlace::kGone) continue;
    columns.push_back(BlockColumn(b.X_BC.translation(), 0.01));
  }
  return columns;
}

bool LiftEndReachable(const LynxModel& model, const Eigen::Isometry3d& X_BE,
                      const JointVector& q_grasp, double lift_height_m) {
  Eigen::Isometry3d X_lift = X_BE;
  X_lift.translation().z() += lift_height_m;
  IkOptions ik;
  ik.q_reference = q_grasp;
  return SolveIk(model, X_lift, ik).exact();
}

bool NothingOn(const BlockMemory& memory, const RememberedBlock& b) {
  for (const RememberedBlock& o : memory.blocks()) {
    if (o.name == b.name || o.place == BlockPlace::kHeld || o.place == BlockPlace::kGone) continue;
    if ((o.p_B_mean - b.p_B_mean).head<2>().norm() < 1.5 * course::kBlockEdgeM &&
        o.p_B_mean.z() > b.p_B_mean.z() + 0.5 * course::kBlockEdgeM) {
      return false;
    }
  }
  return true;
}

bool TopGraspClear(const LynxModel& model, const BlockMemory& memory, const RememberedBlock& b,
                   const Eigen::Isometry3d& X_BE, const JointVector& q_grasp,
                   const PickOptions& pick) {
  constexpr double kTipBelowCentreM = 0.005;
  const double half_edge = 0.5 * course::kBlockEdgeM;
  const Eigen::Vector3d& c = b.p_B_mean;
  const double psi = std::atan2(X_BE.linear()(1, 0), X_BE.linear()(0, 0));
  const double half_opening = model.gripper.HalfOpeningM(pick.open_mm);
  std::vector<Column> taller;  // neighbours whose tops are above b's
  for (const RememberedBlock& o : memory.blocks()) {
    if (o.name == b.name || o.place == BlockPlace::kHeld || o.place == BlockPlace::kGone) continue;
    const Eigen::Vector3d& p = o.p_B_mean;
    if (p.z() > c.z() + 0.002) taller.push_back(BlockColumn(p, ocp::kFingerClearanceMarginM));
    if (c.z() - kTipBelowCentreM > p.z() + half_edge + 0.002) continue;
    if (ocp::OpenFingerClearance(model.gripper, half_opening, X_BE.translation().head<2>(), psi,
                                 p.head<2>()) < ocp::kFingerClearanceMarginM) {
      return false;
    }
  }
  const auto above = [&](const JointVector& q, const std::vector<Column>& columns, double margin) {
    for (const Eigen::Vector3d& p : GripperPoints(model, q)) {
      for (const Column& col : columns) {
        if ((p.head<2>() - col.center_B).norm() < col.radius_m && p.z() < col.top_z_m + margin) {
          return false;
        }
      }
    }
    return true;
  };
  if (!above(q_grasp, taller, 0.0)) return false;
  Eigen::Isometry3d X_hover = X_BE;
  X_hover.translation().z() += pick.hover_height_m;
  IkOptions ik;
  ik.q_reference = q_grasp;
  const IkResult hover = SolveIk(model, X_hover, ik);
  if (!hover.exact() ||
      !above(hover.solutions.front(), Obstacles(memory, b.name), pick.clearance_margin_m)) {
    return false;
  }
  return LiftEndReachable(model, X_BE, q_grasp, pick.lift_height_m);
}

}  // namespace lynxstack::control
