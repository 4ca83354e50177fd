#pragma once

// What the seed and optimal policies share: each tick it records the arm's
// measured state, updates the block memory (and, if the policy uses one,
// the turntable tracker), steps the current skill, asks the policy for the
// next one when it ends, and turns the arm's motion into a command. The
// command is checked before it leaves: a non-finite set-point is replaced
// by holding the measured configuration, and counted.

#include <memory>
#include <optional>

#include "lynxstack/control/belief/arm_history.h"
#include "lynxstack/control/belief/block_memory.h"
#include "lynxstack/control/motion/arm_motion.h"
#include "lynxstack/control/policies/policy.h"
#include "lynxstack/control/skills/skill.h"
#include "lynxstack/estimators/turntable_tracker.h"

namespace lynxstack::control {

class SkillPolicy : public Policy {
 public:
  JointCommand Step(const Observation& o) final;
  const PolicyStatistics& statistics() const final { return stats_; }
  // The tracker's rate and its standard deviation, once it has an estimate.
  std::optional<RateBelief> turntable_rate() const final;
  std::optional<Eigen::Vector3d> planned_grasp_W() const final;

 protected:
  SkillPolicy(Team team, const ServoOptions& servo, bool use_tracker,
              const estimators::TrackerOptions& tracker = {}, const OpponentOptions& opponent = {});

  // Called every tick before the skill steps (the seed policy reads the
  // blocks' turning from it).
  virtual void Observed(const SkillContext&) {}
  // The next skill, or nullptr to hold still this tick.
  virtual std::unique_ptr<Skill> Decide(SkillContext& ctx) = 0;
  // Called when the current skill ends (succeeded or failed).
  virtual void Finished(Skill& skill, SkillStatus status, SkillContext& ctx) = 0;
  // Whether this tick's Decide held still for the opponent: every block it
  // would take next is within the other arm's reach. Such ticks are not
  // counted as stalled (PolicyStatistics::longest_stall_s).
  virtual bool YieldingToOpponent() const { return false; }

  Team team() const { return team_; }
  const LynxModel& model() const { return model_; }
  const BlockMemory& memory() const { return memory_; }
  const OpponentView& opponent() const { return opponent_; }
  const estimators::TurntableTracker& tracker() const { return tracker_; }
  PolicyStatistics& stats() { return stats_; }

 private:
  Team team_;
  LynxModel model_;
  ArmMotion arm_;
  ArmHistory history_;
  BlockMemory memory_;
  OpponentView opponent_;
  bool use_tracker_;
  estimators::TurntableTracker tracker_;
  PolicyStatistics stats_;
  // The own towers as last sensed standing: their blocks, for the topple count.
  int tower_blocks_ = 0;
  bool tower_fell_ = false;
  double shrunk_since_s_ = -1.0;  // the towers lower than tower_blocks_ since
  static constexpr double kFallLastsS = 0.5;
  std::unique_ptr<Skill> skill_;
  double skill_start_s_ = 0.0;
  bool started_ = false;
  // Stall accounting: the previous tick's time, whether it ended idle and
  // not yielding, and the run of such time since the last skill ended.
  double last_t_s_ = 0.0;
  bool last_tick_stalled_ = false;
  double stall_run_s_ = 0.0;
};

}  // namespace lynxstack::control
