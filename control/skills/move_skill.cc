#include "lynxstack/control/skills/move_skill.h"

namespace lynxstack::control {

SkillStatus MoveSkill::Step(SkillContext& ctx) {
  const double t = ctx.obs.t_s;
  if (!started_) {
    started_ = true;
    if (ctx.arm.MoveClear(t, q_target_, obstacles_, margin_m_) < 0)
      return Fail(SkillFailure::kNoMove, "no clear move");
    return SkillStatus::kRunning;
  }
  return ctx.arm.Done(t) ? SkillStatus::kSucceeded : SkillStatus::kRunning;
}

}  // namespace lynxstack::control
