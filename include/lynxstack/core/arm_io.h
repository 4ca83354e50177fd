#pragma once

// What flows between a simulated arm and whoever drives it: its state, the
// command (PID set-points), and what a policy observes of the world, once a
// control tick.

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "lynxstack/core/course_world.h"
#include "lynxstack/core/lynx_model.h"

namespace lynxstack {

// Joint positions (rad) and velocities (rad/s) of q1..q5, and the gripper in
// the course's command units: g (mm), 30 fully open, lower is more closed.
// The control tick: the course ran its controllers at 50 Hz.
inline constexpr double kControlPeriodS = 0.02;

struct ArmState {
  JointVector q = JointVector::Zero();
  JointVector qd = JointVector::Zero();
  double gripper_mm = 30.0;
  double gripper_rate_mm_per_s = 0.0;
};

// PID set-points. q_ref as the course's command(); qd_ref a velocity
// feed-forward (zero in the course's controllers); gripper g (mm).
struct JointCommand {
  JointVector q_ref = JointVector::Zero();
  JointVector qd_ref = JointVector::Zero();
  double gripper_mm = 30.0;
};

// Everything a policy may know at one control tick. It holds measurements
// only; the simulator's true block poses are not reachable from it.
struct Observation {
  double t_s = 0.0;  // match clock
  Team team = Team::kRed;
  ArmState own;
  ArmState opponent;
  // Samples delivered since the previous observation of this team.
  std::vector<BlockSample> blocks;
  // The course's is_collided(): a contact within the last 0.3 s.
  bool collided = false;
};

}  // namespace lynxstack
