#pragma once

// Choosing how a held block goes onto the tower: gripper down (reachable up
// to layer 2 or 3 only: docs/ARCHITECTURE.md) or the stacking grip
// (grasp_geometry.h), whichever is reachable with its approach point and
// leaves the white face up, else whichever is reachable.

#include <optional>

#include <Eigen/Geometry>

#include "lynxstack/core/lynx_model.h"

namespace lynxstack::control {

struct PlacementChoice {
  Eigen::Matrix3d R_BE = Eigen::Matrix3d::Identity();  // the gripper at the target
  bool stacking_grip = false;
  bool white_up = false;  // the block's white face up once placed
  JointVector q;          // at the target
};

// X_EC: the block's pose in the gripper frame (it keeps it while held).
// p_B_target: the block's centre on the tower; approach_height_m: the
// approach point above it must be reachable too. q_reference ranks IK
// solutions. nullopt if no grip reaches.
std::optional<PlacementChoice> ChoosePlacement(const LynxModel& model,
                                               const Eigen::Isometry3d& X_EC,
                                               const Eigen::Vector3d& p_B_target,
                                               double approach_height_m,
                                               const JointVector& q_reference);

}  // namespace lynxstack::control
