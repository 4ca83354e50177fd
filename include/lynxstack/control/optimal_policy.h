#pragma once

// lynxstack's policy: the turntable tracker's predictions, Ipopt's
// interception plans, placements on the measured top of the tower with the
// grip that turns the white face up, and a choice of the next block by the
// points it adds per second of work. docs/ARCHITECTURE.md, "The match
// controller", says how it decides.

#include <map>
#include <memory>
#include <optional>
#include <string>

#include "lynxstack/control/place_skill.h"
#include "lynxstack/control/skill_policy.h"
#include "lynxstack/ocp/interception.h"

namespace lynxstack::control {

struct OptimalPolicyOptions {
  BlockSet blocks = BlockSet::kAll;
  double squeeze_mm = -15.0;
  // The gripper comes down on a turning block this open: 5 mm each side of
  // the block, so the pads' outsides are 8 mm closer in than fully open and
  // clear more neighbours.
  double intercept_open_mm = 18.0;
};

class OptimalPolicy final : public SkillPolicy {
 public:
  explicit OptimalPolicy(Team team, const OptimalPolicyOptions& options = {});
  ~OptimalPolicy() override;
  PolicyKind kind() const override { return PolicyKind::kOptimal; }

 private:
  std::unique_ptr<Skill> Decide(SkillContext& ctx) override;
  void Finished(Skill& skill, SkillStatus status, SkillContext& ctx) override;

  std::unique_ptr<Skill> DecidePick(SkillContext& ctx);
  std::unique_ptr<Skill> DecidePlace(SkillContext& ctx);
  std::unique_ptr<Skill> DecideIntercept(SkillContext& ctx);
  // The faces whose grasp turns the block's white face up under the
  // stacking grip (kAllFaces if none can).
  unsigned WhiteFaceMask(const SkillContext& ctx, const std::string& block) const;

  OptimalPolicyOptions options_;
  PlaceOptions place_options_;
  std::unique_ptr<ocp::InterceptionPlanner> planner_;
  std::optional<HeldBlock> holding_;
  int place_failures_ = 0;  // of the block held
  // Blocks whose pick failed, and when: not tried again for a while.
  std::map<std::string, double> failed_at_s_;
};

}  // namespace lynxstack::control
