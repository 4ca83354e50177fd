#pragma once

// Whether the open fingers, coming down on a block, clear a neighbour.
//
// In the horizontal plane each open finger is a rectangle in the gripper's
// frame, x in [w_o, w_o + thickness] (and mirrored), |y| <= width / 2, with
// w_o the half opening of the pads (GripperModel::HalfOpeningM of the
// command the gripper comes down with); a neighbouring 20 mm cube, any
// yaw, is its circumscribed disc (radius 10 sqrt(2) mm). The clearance is
// the smaller of the two rectangle-to-disc distances; negative when they
// overlap. The interception planner keeps it on turning blocks; the match
// controller on blocks at rest (a pick from the goal).

#include <Eigen/Core>

#include "lynxstack/core/lynx_model.h"

namespace lynxstack::ocp {

// p_E: the gripper centre, psi: the heading of its x axis (both horizontal,
// base frame); p_block: the neighbour's centre; half_opening_m: w_o.
double OpenFingerClearance(const GripperModel& gripper, double half_opening_m,
                           const Eigen::Vector2d& p_E, double psi, const Eigen::Vector2d& p_block);

// Fingers must clear neighbours by this much (m).
inline constexpr double kFingerClearanceMarginM = 0.002;

}  // namespace lynxstack::ocp
