#pragma once

// Internal to lynxstack::ocp: the open fingers' clearance
// (lynxstack/ocp/finger_clearance.h) to the turning blocks around a grasp.

#include <Eigen/Core>
#include <vector>

#include "lynxstack/core/lynx_model.h"
#include "lynxstack/ocp/block_motion.h"
#include "lynxstack/ocp/finger_clearance.h"

namespace lynxstack::ocp::internal {

// The smallest clearance to any of `others` at time t (+infinity if none),
// the gripper at p_E heading psi; only neighbours whose top the finger tips
// (5 mm past the gripper centre) are below, within 2 mm, count.
double ClearanceToOthers(const GripperModel& gripper, double half_opening_m,
                         const Eigen::Vector3d& p_E, double psi,
                         const std::vector<const BlockMotion*>& others, double t_s);

}  // namespace lynxstack::ocp::internal
