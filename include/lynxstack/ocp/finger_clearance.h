#pragma once

// Whether the open fingers, coming down on a block, clear a neighbour.
//
// In the horizontal plane each open finger is a rectangle in the gripper's
// frame, x in [w_o, w_o + thickness] (and mirrored), |y| <= width / 2, with
// w_o the half opening of the pads (GripperModel::HalfOpeningM of the
// command the gripper comes down with); a neighbouring 20 mm cube, any
// yaw, is its circumscribed disc (radius 10 sqrt(2) mm). The clearance is
// the smaller of the two rectangle-to-disc distances; negative when they
// overlap. The match controller keeps it on blocks at rest (a pick from the
// goal: a block there may lie tilted). On the turning table, where each
// block's yaw is tracked, the interception planner keeps the exact one,
// FingerClearanceToCube.

#include <Eigen/Core>

#include "lynxstack/core/lynx_model.h"

namespace lynxstack::ocp {

// p_E: the gripper centre, psi: the heading of its x axis (both horizontal,
// base frame); p_block: the neighbour's centre; half_opening_m: w_o.
double OpenFingerClearance(const GripperModel& gripper, double half_opening_m,
                           const Eigen::Vector2d& p_E, double psi, const Eigen::Vector2d& p_block);

// The same against the neighbour's true footprint, a square of the block's
// edge turned to yaw_block (a face normal's heading): the distance between
// the finger rectangles and the square (separating-axis test, then the
// nearest vertex and edge); when they overlap, minus their least overlap
// along an edge normal. At least OpenFingerClearance; up to 4.1 mm more
// (the disc's radius less the half edge) where a face is presented to a finger.
double FingerClearanceToCube(const GripperModel& gripper, double half_opening_m,
                             const Eigen::Vector2d& p_E, double psi, const Eigen::Vector2d& p_block,
                             double yaw_block);

// The distance between two blocks' squares (centres and face normals'
// headings), negative when they overlap, as FingerClearanceToCube.
double CubeToCubeClearance(const Eigen::Vector2d& p_a, double yaw_a, const Eigen::Vector2d& p_b,
                           double yaw_b);

// Fingers must clear neighbours by this much (m).
inline constexpr double kFingerClearanceMarginM = 0.002;

}  // namespace lynxstack::ocp
