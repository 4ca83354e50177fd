#pragma once

// The point-to-point planner: the closed form first, Ipopt on the program
// point_to_point_problem.h states when it breaks a constraint.

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "lynxstack/core/lynx_model.h"
#include "lynxstack/ocp/arm_occupancy.h"
#include "lynxstack/ocp/point_to_point_problem.h"

namespace lynxstack::ocp {

// One planner per thread (MUMPS is not thread-safe).
class PointToPointPlanner {
 public:
  explicit PointToPointPlanner(const LynxModel& model, const PointToPointOptions& options = {});
  ~PointToPointPlanner();
  PointToPointPlanner(const PointToPointPlanner&) = delete;
  PointToPointPlanner& operator=(const PointToPointPlanner&) = delete;

  // From (q0, qd0) at t0, the gripper pointing down (within 5 degrees), to
  // the gripper-down pose X_BE_target (its z axis must point down within 5
  // degrees; its x axis's heading is the fingers' yaw). Never throws:
  // kInvalidInput for a non-finite state or a start or target not gripper
  // down, kNoStart when the target, its hover point or the lift point has
  // no exact inverse kinematics. With other_arm, the samples keep the own
  // arm's points the settings' other_arm_clearance_m from its forecast
  // occupancy at their times, and a plan that comes within the points'
  // radii of it (checked at 5 ms) is kBlockedByOtherArm (interception.h).
  PointToPointResult Plan(const JointVector& q0, const JointVector& qd0, double t0_s,
                          const Eigen::Isometry3d& X_BE_target,
                          const ArmOccupancy* other_arm = nullptr);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lynxstack::ocp
