#pragma once

// A move to a configuration, clear of the columns given (ArmMotion's
// MoveClear), done when the path ends.

#include <vector>

#include "lynxstack/control/motion/clearance.h"
#include "lynxstack/control/skills/skill.h"

namespace lynxstack::control {

class MoveSkill : public Skill {
 public:
  MoveSkill(const JointVector& q_target, std::vector<Column> obstacles, double margin_m = 0.01)
      : q_target_(q_target), obstacles_(std::move(obstacles)), margin_m_(margin_m) {}
  const char* name() const override { return "move"; }
  SkillStatus Step(SkillContext& ctx) override;

 private:
  JointVector q_target_;
  std::vector<Column> obstacles_;
  double margin_m_;
  bool started_ = false;
};

}  // namespace lynxstack::control
