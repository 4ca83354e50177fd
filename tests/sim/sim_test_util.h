#pragma once

// Helpers for the simulator's tests: run for a while, drive an arm with the
// course's set_pos through IK.

#include <cmath>

#include "lynxstack/core/course_world.h"
#include "lynxstack/core/cube_grasps.h"
#include "lynxstack/core/geometry.h"
#include "lynxstack/core/inverse_kinematics.h"
#include "lynxstack/sim/course_sim.h"

namespace lynxstack::sim::test {

inline void RunFor(CourseSim& sim, double seconds) {
  const int ticks = int(std::lround(seconds / sim.config().control_period_s));
  for (int k = 0; k < ticks; ++k) sim.Step();
}

// Runs until the team's set_pos interpolation is done, then `extra` seconds.
inline void RunUntilArrived(CourseSim& sim, Team team, double extra) {
  while (sim.Interpolating(team)) sim.Step();
  RunFor(sim, extra);
}

// The IK solution nearest to q = 0 for a world-frame end-effector pose.
inline JointVector IkWorld(Team team, const Eigen::Isometry3d& X_WE) {
  const IkResult ik = SolveIk(LynxModel::Al5d(), X_WBase(team).inverse() * X_WE);
  if (!ik.exact()) return JointVector::Constant(std::nan(""));
  return ik.solutions.front();
}

// A top-grasp end-effector pose (z_E down) at p_W with the fingers closing
// along the world direction at yaw (rad).
inline Eigen::Isometry3d TopGraspPose(const Eigen::Vector3d& p_W, double yaw) {
  return MakePose(TopGraspRotation(yaw), p_W);
}

// IK for a top grasp at p_W, trying the fingers along yaw, yaw + pi/2, ...
// (a cube looks the same every quarter turn); NaN if none is reachable.
inline JointVector TopGraspIk(Team team, const Eigen::Vector3d& p_W, double yaw) {
  for (int k = 0; k < 4; ++k) {
    const JointVector q = IkWorld(team, TopGraspPose(p_W, yaw + k * M_PI / 2));
    if (q.allFinite()) return q;
  }
  return JointVector::Constant(std::nan(""));
}

}  // namespace lynxstack::sim::test
