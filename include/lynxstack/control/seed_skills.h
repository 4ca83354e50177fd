#pragma once

// The seed report's skills (seed_policy.h), on the course's plain
// set-points: Command holds a configuration as the PID set-point until the
// arm is there (the report's command() with its sleep timers), Interpolate
// is the course's set_pos() from the measured configuration.

#include <Eigen/Geometry>
#include <functional>
#include <string>

#include "lynxstack/control/seed_policy.h"
#include "lynxstack/control/skill.h"

namespace lynxstack::control {

// 1.2.2 (and 1.2.3's side grasp, approached the same way, from above).
class SeedStaticPick : public Skill {
 public:
  SeedStaticPick(std::string block, const Eigen::Isometry3d& X_BE_grasp, const JointVector& q_grasp,
                 const SeedPolicyOptions& options);
  const char* name() const override { return "seed_static_pick"; }
  std::string target() const override { return block_; }
  SkillStatus Step(SkillContext& ctx) override;

 private:
  enum class Phase { kStart, kHover, kDown, kClose, kUp, kCheck };
  std::string block_;
  Eigen::Isometry3d X_BE_grasp_;
  JointVector q_grasp_, q_hover_;
  SeedPolicyOptions options_;
  Phase phase_ = Phase::kStart;
  double phase_start_s_ = 0.0;
  double block_z_before_ = 0.0;
};

// 1.3.2 and 1.3.3. `rate` gives the block's observed turning rate (rad/s).
class SeedDynamicPick : public Skill {
 public:
  SeedDynamicPick(std::string block, std::function<double()> rate,
                  const SeedPolicyOptions& options);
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
  SeedPolicyOptions options_;
  Phase phase_ = Phase::kStart;
  double phase_start_s_ = 0.0;
  JointVector q_raise_;
};

// 1.4.
class SeedStack : public Skill {
 public:
  SeedStack(std::string block, const SeedPolicyOptions& options);
  const char* name() const override { return "seed_stack"; }
  std::string target() const override { return block_; }
  SkillStatus Step(SkillContext& ctx) override;

 private:
  enum class Phase { kStart, kTravel, kAbove, kDown, kOpen, kUp };
  std::string block_;
  SeedPolicyOptions options_;
  Phase phase_ = Phase::kStart;
  double phase_start_s_ = 0.0;
  JointVector q_travel_, q_above_, q_release_, q_away_;
};

}  // namespace lynxstack::control
