#pragma once

// A skill's own move planned again round the other arm's forecast.
//
// ArmMotion's closed forms (MoveTo, MoveClear) know nothing of the other
// arm. When the move a skill has just set would meet the forecast's
// occupancy (ocp::FirstArmContactS: a link of the own arm within a
// capsule), the point-to-point planner (ocp/point_to_point.h) plans it
// again, from where the arm is now on its path (position and velocity),
// with the occupancy as time-indexed keep-outs: it may go round the
// capsules, or slower so that they pass first. Its plan replaces the move
// when it keeps clear of the forecast at the 5 ms the planner checks (the
// planners' points on the arm, FirstArmContactS; a held block is not one)
// and of the skill's columns as the closed form had to (PathClearance, the
// held block included). Otherwise the closed form stays: a move with no
// clear plan is no worse than before. The planner's lift and descent are
// vertical (within its corridor) and it starts and ends gripper down: a
// move under way sideways, or with the wrist turned, finds no plan.

#include <Eigen/Geometry>
#include <vector>

#include "lynxstack/control/motion/arm_motion.h"
#include "lynxstack/control/motion/clearance.h"
#include "lynxstack/ocp/arm_occupancy.h"
#include "lynxstack/ocp/point_to_point.h"

namespace lynxstack::control {

struct AroundOtherArm {
  ocp::PointToPointPlanner* planner = nullptr;   // none: no re-plan
  const ocp::ArmOccupancy* occupancy = nullptr;  // none: nothing to go round
  std::vector<Column> columns;
  double margin_m = 0.01;  // above the columns' tops, as the closed form keeps
  const Eigen::Isometry3d* X_EC_held = nullptr;
};

// The first time in [t, arm's end] the move the arm follows meets the
// occupancy; +infinity if it does not (or there is no occupancy).
double MoveMeetsOtherArmS(const ArmMotion& arm, const ocp::ArmOccupancy* occupancy, double t_s);

// If the arm's move from t meets the occupancy, plans it again to the
// gripper-down pose X_BE_target (where the move ends) and follows the
// plan if it keeps clear; returns the move's end time either way (the
// plan's, or the arm's as it was).
double GoRoundOtherArm(ArmMotion& arm, double t_s, const Eigen::Isometry3d& X_BE_target,
                       const AroundOtherArm& around);

}  // namespace lynxstack::control
