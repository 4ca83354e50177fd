#pragma once

// An arm's gripper pointing down (z_E along -z), heading radially from its
// base axis as a top grasp does: the pose over a point, the pose as far
// towards one as it reaches, and how far from its base axis it reaches.
// Points in that arm's own base frame. What ArmForecast's goal and chaser
// hypotheses aim for.

#include <Eigen/Core>

#include "lynxstack/core/lynx_model.h"

namespace lynxstack::control {

// The gripper-down configuration over p, nearest q_ref: false if none.
bool GripperDownOver(const LynxModel& model, const Eigen::Vector3d& p, const JointVector& q_ref,
                     JointVector* q);

// The gripper-down pose over p, or, if none reaches it, over the point as
// far towards p (horizontally, from the base axis, to 0.3 % of the
// distance) as one reaches: a chaser's aim. False if not even a fifth of
// the way is reachable.
bool GripperDownToward(const LynxModel& model, const Eigen::Vector3d& p, const JointVector& q_ref,
                       JointVector* q);

// The farthest a gripper-down pose (the joints within their limits)
// reaches from the base axis, at heights 0.04 to 0.30 m over the base (to
// a micrometre): a chaser's reach.
double GripperDownReachM(const LynxModel& model);

}  // namespace lynxstack::control
