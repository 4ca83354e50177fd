#include "lynxstack/control/skills/retreat_skill.h"

#include "lynxstack/core/forward_kinematics.h"
#include "lynxstack/core/inverse_kinematics.h"

namespace lynxstack::control {

SkillStatus RetreatSkill::Step(SkillContext& ctx) {
  const double t = ctx.obs.t_s;
  ArmMotion& arm = ctx.arm;
  if (!started_) {
    started_ = true;
    const Eigen::Isometry3d X = EndEffectorPose(arm.model(), arm.ReferenceQ(t));
    const Eigen::Vector3d back =
        -Eigen::Vector3d(X.translation().x(), X.translation().y(), 0).normalized();
    // Less far when the full retreat is out of reach.
    for (const double s : {1.0, 0.6, 0.3}) {
      Eigen::Isometry3d X_to = X;
      X_to.translation() += s * (options_.up_m * Eigen::Vector3d::UnitZ() + options_.back_m * back);
      if (arm.MoveLine(t, X_to, options_.duration_s)) return SkillStatus::kRunning;
    }
    // No straight way: to the start configuration, up beside the table.
    arm.MoveTo(t, JointVector::Zero());
    return SkillStatus::kRunning;
  }
  return arm.Done(t) ? SkillStatus::kSucceeded : SkillStatus::kRunning;
}

}  // namespace lynxstack::control
