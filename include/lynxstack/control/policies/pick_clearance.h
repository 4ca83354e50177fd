#pragma once

// Whether a pick can be made clear of the other blocks, as the optimal
// policy checks it before choosing one (the skills check their own moves
// again as they go).

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "lynxstack/control/belief/block_memory.h"
#include "lynxstack/control/motion/clearance.h"
#include "lynxstack/control/skills/pick_skill.h"
#include "lynxstack/core/lynx_model.h"

namespace lynxstack::control {

// The columns every move keeps above: the blocks on the platforms and the
// turntable and the tower (all but `except`).
std::vector<Column> Obstacles(const BlockMemory& memory, const std::string& except);

// Whether a top pick's straight lift from the grasp X_BE (configuration
// q_grasp) ends within reach: at the edge of the reach a grasp can be, its
// lift not (the goal's far half gripper down).
bool LiftEndReachable(const LynxModel& model, const Eigen::Isometry3d& X_BE,
                      const JointVector& q_grasp, double lift_height_m);

// Whether no block lies on the resting block b or leans on it: no centre
// within an edge and a half horizontally and more than half an edge higher.
bool NothingOn(const BlockMemory& memory, const RememberedBlock& b);

// Whether a top grasp of the resting block b, at configuration q_grasp,
// can come down without touching another block (NothingOn is the
// caller's): at the pick's hover point the gripper, open, above every
// other block's column (the columns the move there keeps above,
// Obstacles); and on the way down and at the grasp the open fingers clear
// of every neighbour whose top is above their tips, by the interception
// planner's test and margin (ocp/finger_clearance.h), and no point of the
// gripper at the grasp inside the column, widened by that margin, of a
// neighbour whose top is above b's (a stack beside it); and the lift's end
// within reach.
bool TopGraspClear(const LynxModel& model, const BlockMemory& memory, const RememberedBlock& b,
                   const Eigen::Isometry3d& X_BE, const JointVector& q_grasp,
                   const PickOptions& pick);

}  // namespace lynxstack::control
