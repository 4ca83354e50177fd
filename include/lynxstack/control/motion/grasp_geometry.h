#pragma once

// Gripper orientations the skills use, and where a held block's faces end
// up when the gripper turns. All in one robot's base frame B.
//
//  - Top grasp (core's TopGraspRotation): z_E straight down, the fingers
//    closing along the heading psi; then y_E = z_E x x_E has heading
//    psi - pi/2.
//  - Stacking grip (the seed report's 1.4): z_E horizontal, pointing from
//    the base axis towards the target, y_E straight up, x_E = y_E x z_E.
//    On the AL5D this is q5 = -pi/2; the y_E-down twin would need
//    q5 = +pi/2, past the joint's 1.5 rad limit.
// A block held between the fingers keeps its pose in E (X_EC), so with the
// gripper at R_BE its rotation is R_BE R_EC: a top grasp turned into the
// stacking grip puts on top the face that +y_E pointed at.

#include <Eigen/Geometry>

namespace lynxstack::control {

Eigen::Matrix3d StackingGripRotation(const Eigen::Vector3d& p_B_target);

// Whether a block rotation has its white face (+z) up, as the referee
// counts it (world z component > 0.9; base and world z agree).
inline bool WhiteFaceUp(const Eigen::Matrix3d& R_BC) { return R_BC(2, 2) > 0.9; }

// The heading (rad) of the cube's horizontal face normal that the white face
// has, if the white face is a side face (its axis within 0.3 of horizontal);
// otherwise nan.
double WhiteFaceHeading(const Eigen::Matrix3d& R_BC);

// The top-grasp yaw (rad) whose +y_E points at a side white face of
// heading h: psi = h + pi/2.
inline double TopGraspYawForWhiteOnTop(double white_heading_rad) {
  return white_heading_rad + 1.5707963267948966;
}

}  // namespace lynxstack::control
