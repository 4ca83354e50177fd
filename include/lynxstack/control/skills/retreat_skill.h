#pragma once

// Backing off: the gripper straight up and towards the own base (out of
// the shared space over the turntable), or where that has no inverse
// kinematics to the start configuration, high beside the table; then done.
// After a collision, or when the opponent's arm comes close (the seed
// report's 3.1.5).

#include "lynxstack/control/skills/skill.h"

namespace lynxstack::control {

struct RetreatOptions {
  double up_m = 0.05;
  double back_m = 0.06;
  double duration_s = 0.35;
};

class RetreatSkill : public Skill {
 public:
  explicit RetreatSkill(const RetreatOptions& options = {}) : options_(options) {}
  const char* name() const override { return "retreat"; }
  SkillStatus Step(SkillContext& ctx) override;

 private:
  RetreatOptions options_;
  bool started_ = false;
};

}  // namespace lynxstack::control
