#pragma once

// The seed report's skills (policies/seed_policy.h), on the course's plain
// set-points: Command holds a configuration as the PID set-point until the
// arm is there (the report's command() with its sleep timers), Interpolate
// is the course's set_pos() from the measured configuration.

#include <Eigen/Geometry>
#include <functional>
#include <string>

#include "lynxstack/control/skills/skill.h"

namespace lynxstack::control {

// The seed strategy's tunings its skills play by (the policy's own, its
// domains and its rate baseline, are in seed_policy.h).
struct SeedSkillOptions {
  double t_future_s = 0.2;  // 1.3.2's look-ahead
  JointVector q_ready = (JointVector() << 1.0, 0.0, 0.0, 0.0, 0.0).finished();
  double ready_gripper_mm =
      30.0;  // the report's 15 leaves 3 mm a side: fingers land on the block here
  double dynamic_hover_m = 0.03;  // the first way-point above the predicted grasp
  double reached_rad = 0.05;      // ||q - q_target|| for "there" (1.3.2's L2 norm)
  double grasp_reached_rad = 0.03;
  double command_timeout_s = 2.0;
  double static_hover_m = 0.04;  // 1.2.2
  // The course's PID leaves the arm sagging under gravity (its integral term
  // is clamped); the report tuned its targets by hand in Gazebo, these are
  // the sags measured here at each kind of target (docs/RESULTS.md): the
  // targets are raised by them. Platforms and table: 5 mm or more (the
  // finger tips then rest on the surface); over the goal gripper down
  // 15 mm; in the stacking grip 12 to 14 mm.
  double platform_z_comp_m = 0.005;
  double goal_down_z_comp_m = 0.015;
  double stack_z_comp_m = 0.013;
  double close_mm = -5.0;
  double open_mm = 30.0;
  double close_wait_s = 0.4;
  double dynamic_lift_m = 0.03;     // 1.3.3
  double stack_above_m = 0.005;     // 1.4: first above the stack, then
  double stack_release_m = 0.0005;  // ... this far above it
  double stack_travel_m = 0.04;     // arriving this far above the release
  double first_travel_m = 0.02;     // ... for the first block, gripper down
  double stack_depart_m = 0.07;     // leaving this far up (and back, in the stacking grip)
  // 1.1.2's moves, each case at its own speed (rad/s on the farthest
  // joint): free moves and carries as set_pos() way-points at a tuned speed
  // (the course's command() steps whip the arm at its effort limits and fling
  // a held block, measured), careful ones at set_pos()'s own 0.625.
  double free_speed_rad_per_s = 2.5;
  double carry_speed_rad_per_s = 1.5;
  double careful_speed_rad_per_s = 0.625;
  double lifted_m = 0.015;  // the pick's height check
};

// 1.2.2 (and 1.2.3's side grasp, approached the same way, from above).
class SeedStaticPick : public Skill {
 public:
  SeedStaticPick(std::string block, const Eigen::Isometry3d& X_BE_grasp, const JointVector& q_grasp,
                 const SeedSkillOptions& options);
  const char* name() const override { return "seed_static_pick"; }
  std::string target() const override { return block_; }
  SkillStatus Step(SkillContext& ctx) override;

 private:
  enum class Phase { kStart, kHover, kDown, kClose, kUp, kCheck };
  std::string block_;
  Eigen::Isometry3d X_BE_grasp_;
  JointVector q_grasp_, q_hover_;
  SeedSkillOptions options_;
  Phase phase_ = Phase::kStart;
  double phase_start_s_ = 0.0;
  double block_z_before_ = 0.0;
};

// 1.3.2 and 1.3.3. `rate` gives the block's observed turning rate (rad/s).
class SeedDynamicPick : public Skill {
 public:
  SeedDynamicPick(std::string block, std::function<double()> rate, const SeedSkillOptions& options);
  const char* name() const override { return "seed_dynamic_pick"; }
  std::string target() const override { return block_; }
  SkillStatus Step(SkillContext& ctx) override;

 private:
  enum class Phase { kStart, kReady, kHover, kDescend, kClose, kRaise, kCheck };
  // The top grasp of the block's pose predicted t_future ahead, nearest the
  // arm's configuration; false if none is reachable.
  bool PredictedGrasp(const SkillContext& ctx, Eigen::Isometry3d* X_BE, JointVector* q) const;
  std::string block_;
  std::function<double()> rate_;
  SeedSkillOptions options_;
  Phase phase_ = Phase::kStart;
  double phase_start_s_ = 0.0;
  JointVector q_raise_;
};

// 1.4.
class SeedStack : public Skill {
 public:
  SeedStack(std::string block, const SeedSkillOptions& options);
  const char* name() const override { return "seed_stack"; }
  std::string target() const override { return block_; }
  SkillStatus Step(SkillContext& ctx) override;

 private:
  enum class Phase { kStart, kTravel, kAbove, kDown, kOpen, kUp };
  std::string block_;
  SeedSkillOptions options_;
  Phase phase_ = Phase::kStart;
  double phase_start_s_ = 0.0;
  JointVector q_travel_, q_above_, q_release_, q_away_;
};

}  // namespace lynxstack::control
