#pragma once

// The last check between a policy and the motors. Every command a policy
// returns passes through a CommandGuard before the simulator applies it:
// one with a non-finite entry, a joint set-point outside the joint limits,
// a velocity feed-forward beyond a joint's velocity limit or a gripper
// command outside [command_min_mm, command_max_mm] is never applied. It is
// replaced by a safe hold, the last command that was applied with its
// velocity feed-forward zeroed (before the first, the course's start: q = 0,
// gripper open), and counted. The PID then keeps the arm where it was
// holding it and a held block stays held. (Not the measured configuration:
// re-centred on it every tick, the set-point would follow the arm's sag
// under gravity down, tick after tick.) A policy that keeps sending bad
// commands keeps its arm still.

#include "lynxstack/core/arm_io.h"
#include "lynxstack/core/lynx_model.h"

namespace lynxstack::control {

// Commands the guard replaced, by the first reason each failed.
struct GuardStatistics {
  int non_finite = 0;
  int out_of_limit = 0;
  int held() const { return non_finite + out_of_limit; }
};

class CommandGuard {
 public:
  explicit CommandGuard(const LynxModel& model);

  // The command to apply: `c` itself when it is finite and within limits,
  // else the safe hold.
  JointCommand Apply(const JointCommand& c);

  const GuardStatistics& statistics() const { return stats_; }

 private:
  JointVector lower_rad_, upper_rad_, velocity_rad_per_s_;
  double gripper_min_mm_, gripper_max_mm_;
  JointCommand last_;  // the last command applied, at rest
  GuardStatistics stats_;
};

}  // namespace lynxstack::control
