#include "lynxstack/control/pick_skill.h"

#include <utility>

#include "lynxstack/control/grasp_geometry.h"
#include "lynxstack/core/geometry.h"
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

SidePickSkill::SidePickSkill(std::string block, const Eigen::Vector3d& p_B_block,
                             std::vector<Column> obstacles, const SidePickOptions& options)
    : block_(std::move(block)), obstacles_(std::move(obstacles)), options_(options) {
  held_.name = block_;
  const Eigen::Vector3d p = p_B_block + options.grasp_raise_m * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d in = Eigen::Vector3d(p.x(), p.y(), 0.0).normalized();
  X_BE_grasp_ = MakePose(StackingGripRotation(p), p);
  const Eigen::Vector3d s = p - options.standoff_m * in;
  X_BE_standoff_ = MakePose(StackingGripRotation(s), s);
}

SkillStatus SidePickSkill::Step(SkillContext& ctx) {
  const double t = ctx.obs.t_s;
  ArmMotion& arm = ctx.arm;
  const RememberedBlock* b = ctx.memory.Find(block_);
  if (b == nullptr) return Fail("the block was never seen");
  const PickOptions& po = options_.pick;
  switch (phase_) {
    case Phase::kStart: {
      ++ctx.stats.picks_attempted;
      block_z_before_ = b->X_BC.translation().z();
      Eigen::Isometry3d X_above = X_BE_standoff_;
      X_above.translation().z() += options_.above_m;
      IkOptions ik;
      ik.q_reference = arm.ReferenceQ(t);
      const IkResult above = SolveIk(arm.model(), X_above, ik);
      if (!above.exact() || !SolveIk(arm.model(), X_BE_grasp_, ik).exact()) {
        return Fail("the side grasp or its way-points are out of reach");
      }
      arm.set_gripper_mm(po.open_mm);
      phase_end_s_ = arm.MoveClear(t, above.solutions.front(), obstacles_, po.clearance_margin_m, po.limits);
      if (phase_end_s_ < 0) return Fail("no clear move to the side approach");
      phase_ = Phase::kAbove;
      return SkillStatus::kRunning;
    }
    case Phase::kAbove:
      if (!arm.Done(t)) return SkillStatus::kRunning;
      if (!arm.MoveLine(t, X_BE_standoff_, po.descend_duration_s)) return Fail("no way down to the side approach");
      phase_ = Phase::kDown;
      return SkillStatus::kRunning;
    case Phase::kDown:
      if (!arm.Done(t)) return SkillStatus::kRunning;
      if (!arm.MoveLine(t, X_BE_grasp_, options_.move_in_duration_s)) return Fail("no straight way in");
      phase_ = Phase::kIn;
      return SkillStatus::kRunning;
    case Phase::kIn:
      if (!arm.Done(t)) return SkillStatus::kRunning;
      arm.set_gripper_mm(po.squeeze_mm);
      phase_end_s_ = t + po.close_duration_s;
      phase_ = Phase::kClose;
      return SkillStatus::kRunning;
    case Phase::kClose: {
      if (t < phase_end_s_) return SkillStatus::kRunning;
      Eigen::Isometry3d X_lift = X_BE_grasp_;
      X_lift.translation().z() += po.lift_height_m;
      if (!arm.MoveLine(t, X_lift, po.lift_duration_s)) return Fail("no straight lift");
      phase_ = Phase::kLift;
      return SkillStatus::kRunning;
    }
    case Phase::kLift:
      if (!arm.Done(t)) return SkillStatus::kRunning;
      phase_end_s_ = t + po.verify_timeout_s;
      phase_ = Phase::kVerify;
      [[fallthrough]];
    case Phase::kVerify:
      if (b->latest.capture_time_s >= phase_end_s_ - po.verify_timeout_s &&
          b->place == BlockPlace::kHeld &&
          b->X_BC.translation().z() > block_z_before_ + 0.5 * po.lift_height_m) {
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
