#pragma once

// The race for the turntable's blocks: whether the other arm plays for
// them, which blocks it is at, and how long the optimal policy has waited
// for one to come free.

#include "lynxstack/control/belief/block_memory.h"
#include "lynxstack/control/skills/skill.h"

namespace lynxstack::control {

struct RaceOptions {
  // While the opponent races for the turntable's blocks, the ones taken are
  // set down on the own platforms (parking.h) and stacked when it is empty.
  bool park_when_contested = true;
  // A turntable block is left alone while the opponent's hand is coming
  // down (below opponent_reach_z_m) within opponent_clearance_m of it,
  // horizontally, and while its gripper is within opponent_race_m of it
  // (InterceptOptions::opponent_race_m, which says why).
  double opponent_clearance_m = 0.10;
  double opponent_reach_z_m = 0.16;
  double opponent_race_m = 0.08;
};

class Race {
 public:
  explicit Race(const RaceOptions& options) : options_(options) {}

  // Whether a race is on: the opponent plays and the turntable still has
  // blocks (only with park_when_contested).
  bool On(const SkillContext& ctx) const;
  // Whether the opponent is at the turntable block b.
  bool Contested(const SkillContext& ctx, const RememberedBlock& b) const;

  // The wait for a turntable block to come free: true once wait_s have
  // passed since the first call after a Reset (that call starts it).
  bool Waited(double t_s, double wait_s) {
    if (wait_since_s_ < 0.0) wait_since_s_ = t_s;
    return t_s - wait_since_s_ >= wait_s;
  }
  void ResetWait() { wait_since_s_ = -1.0; }

 private:
  RaceOptions options_;
  double wait_since_s_ = -1.0;
};

}  // namespace lynxstack::control
