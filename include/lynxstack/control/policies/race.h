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
  // A turntable block is left alone while the other arm's forecast (its
  // most likely hypothesis, arm_forecast.h) brings its gripper within
  // contest_radius_m of it, horizontally, and lower than contest_height_m
  // above its top (its finger tips, 5 mm past the gripper centre, within
  // 7 mm of it), within contest_horizon_s: it is closing on it (a race not
  // to run). An arm that stays above the blocks contests none (the parker
  // holds its gripper centre 25 mm above them, sagging a few mm); the
  // planners keep clear of it.
  double contest_radius_m = 0.06;
  double contest_height_m = 0.012;
  double contest_horizon_s = 1.0;
  double contest_memory_s = 5.0;
  // While a race is on, no approach starts while the opponent's gripper is
  // this close to the grasp (InterceptOptions::race_refused_within_m,
  // which says why); a nudge to the block, race or not, whenever the
  // other arm moves (NudgeSkillOptions::opponent_race_m).
  double opponent_race_m = 0.08;
};

class Race {
 public:
  explicit Race(const RaceOptions& options) : options_(options) {}

  // Whether a race is on: the opponent plays for the turntable's blocks
  // (it has taken one or come down to its own statics, or within the last
  // contest_memory_s came down to the table's blocks,
  // OpponentView::last_reached_down_s, or for one, Contested) and
  // the turntable still has blocks (only with park_when_contested). An arm
  // that stands or moves above the blocks races for none.
  bool On(const SkillContext& ctx) const;
  // Whether the opponent is at the turntable block b (and, if so, that it
  // plays for them).
  bool Contested(const SkillContext& ctx, const RememberedBlock& b);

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
  double last_contested_s_ = -1e9;
};

}  // namespace lynxstack::control
