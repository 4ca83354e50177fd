#include "lynxstack/control/pick_skill.h"

#include <utility>

#include "lynxstack/core/inverse_kinematics.h"

namespace lynxstack::control {

const char* ToString(SkillStatus status) {
  switch (status) {
    case SkillStatus::kRunning: return "running";
    case SkillStatus::kSucceeded: return "succeeded";
    case SkillStatus::kFailed: return "failed";
  }
  return "unknown";
}

TopPickSkill::TopPickSkill(std::string block, const Eigen::Isometry3d& X_BE_grasp,
                           const JointVector& q_grasp, std::vector<Column> obstacles,
                           const PickOptions& options)
    : block_(std::move(block)), X_BE_grasp_(X_BE_grasp), q_grasp_(q_grasp),
      obstacles_(std::move(obstacles)), options_(options) {
  held_.name = block_;
}

SkillStatus TopPickSkill::Step(SkillContext& ctx) {
  const double t = ctx.obs.t_s;
  ArmMotion& arm = ctx.arm;
  const RememberedBlock* b = ctx.memory.Find(block_);
  if (b == nullptr) return Fail("the block was never seen");
  switch (phase_) {
    case Phase::kStart: {
      ++ctx.stats.picks_attempted;
      block_z_before_ = b->X_BC.translation().z();
      Eigen::Isometry3d X_hover = X_BE_grasp_;
      X_hover.translation().z() += options_.hover_height_m;
      IkOptions ik;
      ik.q_reference = q_grasp_;
      const IkResult hover = SolveIk(arm.model(), X_hover, ik);
      if (!hover.exact()) return Fail("the hover point above the grasp is out of reach");
      arm.set_gripper_mm(options_.open_mm);
      phase_end_s_ = arm.MoveClear(t, hover.solutions.front(), obstacles_,
                                   options_.clearance_margin_m, options_.limits);
      if (phase_end_s_ < 0) return Fail("no clear move to the hover point");
      phase_ = Phase::kApproach;
      return SkillStatus::kRunning;
    }
    case Phase::kApproach:
      if (b->place != BlockPlace::kOwnStaticA && b->place != BlockPlace::kOwnStaticB) {
        return Fail(std::string("the block left its platform (now ") + ToString(b->place) + ")");
      }
      if (!arm.Done(t)) return SkillStatus::kRunning;
      if (!arm.MoveLine(t, X_BE_grasp_, options_.descend_duration_s)) {
        return Fail("no straight descent onto the grasp");
      }
      phase_end_s_ = arm.t_end_s();
      phase_ = Phase::kDescend;
      return SkillStatus::kRunning;
    case Phase::kDescend:
      if (!arm.Done(t)) return SkillStatus::kRunning;
      arm.set_gripper_mm(options_.squeeze_mm);
      phase_end_s_ = t + options_.close_duration_s;
      phase_ = Phase::kClose;
      return SkillStatus::kRunning;
    case Phase::kClose: {
      if (t < phase_end_s_) return SkillStatus::kRunning;
      Eigen::Isometry3d X_lift = X_BE_grasp_;
      X_lift.translation().z() += options_.lift_height_m;
      if (!arm.MoveLine(t, X_lift, options_.lift_duration_s)) return Fail("no straight lift");
      phase_end_s_ = arm.t_end_s();
      phase_ = Phase::kLift;
      return SkillStatus::kRunning;
    }
    case Phase::kLift:
      if (!arm.Done(t)) return SkillStatus::kRunning;
      phase_end_s_ = t + options_.verify_timeout_s;
      phase_ = Phase::kVerify;
      [[fallthrough]];
    case Phase::kVerify:
      // A frame captured after the lift ended shows the block in the grip.
      if (b->latest.capture_time_s >= phase_end_s_ - options_.verify_timeout_s &&
          b->place == BlockPlace::kHeld &&
          b->X_BC.translation().z() > block_z_before_ + 0.5 * options_.lift_height_m) {
        held_.X_EC = b->X_EC;
        held_.X_EC.translation() = b->p_E_mean;
        ++ctx.stats.picks_succeeded;
        return SkillStatus::kSucceeded;
      }
      if (t >= phase_end_s_) return Fail("the block is not in the gripper after the lift");
      return SkillStatus::kRunning;
  }
  return Fail("unknown phase");
}

}  // namespace lynxstack::control
