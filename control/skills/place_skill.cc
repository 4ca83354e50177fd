#include "lynxstack/control/skills/place_skill.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

#include "lynxstack/control/skills/around_other_arm.h"
#include "lynxstack/control/skills/placement.h"
#include "lynxstack/core/forward_kinematics.h"
#include "lynxstack/core/inverse_kinematics.h"

namespace lynxstack::control {

PlaceSkill::PlaceSkill(const HeldBlock& held, const Eigen::Vector3d& p_B_target,
                       const Eigen::Matrix3d& R_BE_place, bool stacking_grip,
                       std::vector<Column> obstacles, const PlaceOptions& options,
                       ocp::PointToPointPlanner* around_other_arm)
    : held_(held),
      p_B_target_(p_B_target),
      R_BE_place_(R_BE_place),
      stacking_grip_(stacking_grip),
      obstacles_(std::move(obstacles)),
      options_(options),
      around_other_arm_(around_other_arm) {}

Eigen::Isometry3d PlaceSkill::GripperTarget() const {
  return GripperPoseForBlock(held_.X_EC,
                             p_B_target_ + options_.release_gap_m * Eigen::Vector3d::UnitZ(),
                             R_BE_place_, stacking_grip_);
}

SkillStatus PlaceSkill::Descend(SkillContext& ctx, const RememberedBlock& b) {
  const double t = ctx.obs.t_s;
  ArmMotion& arm = ctx.arm;
  // The block still settles between the pads after the grasp (they
  // centre it as their squeezes equalise): follow it down to the end,
  // by a few millimetres at most (more is not settling: the block
  // touched something and slid in the grip, or the sensing is off).
  if (b.place == BlockPlace::kHeld && b.samples_in_mean_E > 0) {
    const Eigen::Vector3d p_EC_before = held_.X_EC.translation();
    held_.X_EC.translation() = b.p_E_mean;
    const Eigen::Isometry3d target = GripperTarget();
    const double remaining = arm.t_end_s() - t;
    if ((target.translation() - first_descent_target_.translation()).norm() >
        options_.max_retarget_m) {
      held_.X_EC.translation() = p_EC_before;
    } else if ((target.translation() - descent_target_.translation()).norm() >
                   options_.retarget_m &&
               remaining > 0.06 && arm.MoveLine(t, target, remaining)) {
      descent_target_ = target;
    }
  }
  if (!arm.Done(t)) return SkillStatus::kRunning;
  arm.set_gripper_mm(options_.open_mm);
  released_ = true;
  release_time_s_ = t;
  phase_end_s_ = t + options_.release_duration_s;
  phase_ = Phase::kRelease;
  return SkillStatus::kRunning;
}

SkillStatus PlaceSkill::Release(SkillContext& ctx) {
  const double t = ctx.obs.t_s;
  ArmMotion& arm = ctx.arm;
  if (t < phase_end_s_) return SkillStatus::kRunning;
  // Straight up; near the edge of the workspace (gripper down over the
  // first layer) less high, or up and towards the base. The stacking
  // grip also backs off along -z_E, so that the fingers are clear of the
  // tower's column before the wrist turns them down.
  const Eigen::Isometry3d X = GripperTarget();
  const Eigen::Vector3d towards_base =
      -Eigen::Vector3d(X.translation().x(), X.translation().y(), 0.0).normalized();
  const double back = stacking_grip_ ? options_.stacking_back_off_m : 0.0;
  for (const double up : {1.0, 0.75, 0.5}) {
    for (const double pull : {back, back + 0.02}) {
      Eigen::Isometry3d X_up = X;
      X_up.translation() +=
          up * options_.retreat_height_m * Eigen::Vector3d::UnitZ() + pull * towards_base;
      if (arm.MoveLine(t, X_up, options_.retreat_duration_s)) {
        phase_ = Phase::kRetreat;
        return SkillStatus::kRunning;
      }
    }
  }
  return Fail(SkillFailure::kNoMove, "no straight retreat");
}

void PlaceSkill::CarryAroundOtherArm(SkillContext& ctx) {
  if (around_other_arm_ == nullptr) return;
  const double t = ctx.obs.t_s;
  last_other_arm_check_s_ = t;
  if (stacking_grip_) {
    CarryViaPointOnTheWay(ctx);
    return;
  }
  AroundOtherArm around;
  around.planner = around_other_arm_;
  around.occupancy = ctx.opponent.occupancy();
  around.columns = obstacles_;
  around.margin_m = options_.clearance_margin_m;
  around.X_EC_held = &held_.X_EC;
  GoRoundOtherArm(ctx.arm, t, X_above_, around);
}

void PlaceSkill::CarryViaPointOnTheWay(SkillContext& ctx) {
  const double t = ctx.obs.t_s;
  ArmMotion& arm = ctx.arm;
  const ocp::ArmOccupancy* occupancy = ctx.opponent.occupancy();
  if (via_tried_ || via_) return;
  via_tried_ = true;
  if (!std::isfinite(MoveMeetsOtherArmS(arm, occupancy, t))) return;
  const JointVector q = arm.ReferenceQ(t);
  Eigen::Isometry3d X_via = EndEffectorPose(arm.model(), q);
  const Eigen::Vector3d p = X_via.translation();
  X_via.translation() += options_.via_up_m * Eigen::Vector3d::UnitZ() -
                         options_.via_back_m * Eigen::Vector3d(p.x(), p.y(), 0.0).normalized();
  IkOptions ik;
  ik.q_reference = q;
  const IkResult r = SolveIk(arm.model(), X_via, ik);
  if (!r.exact()) return;
  const JointPath carry = arm.path();
  const double t_end = arm.MoveTo(t, r.solutions.front(), options_.limits);
  const bool clear =
      !std::isfinite(MoveMeetsOtherArmS(arm, occupancy, t)) &&
      PathClearance(arm.model(), arm.path(), t, t_end, obstacles_, &held_.X_EC) >=
          std::min(options_.clearance_margin_m, PathClearance(arm.model(), JointPath::Hold(t, q), t,
                                                              t, obstacles_, &held_.X_EC) -
                                                    1e-3);
  if (clear) {
    via_ = true;
  } else {
    arm.Follow(carry);
  }
}

SkillStatus PlaceSkill::Step(SkillContext& ctx) {
  const double t = ctx.obs.t_s;
  ArmMotion& arm = ctx.arm;
  const RememberedBlock* b = ctx.memory.Find(held_.name);
  if (b == nullptr) return Fail(SkillFailure::kBlockUnseen, "the block was never seen");
  switch (phase_) {
    case Phase::kStart:
      ++ctx.stats.places_attempted;
      [[fallthrough]];
    case Phase::kSetOff: {
      Eigen::Isometry3d X_above = GripperTarget();
      X_above.translation().z() += options_.approach_height_m;
      IkOptions ik;
      ik.q_reference = arm.ReferenceQ(t);
      const IkResult above = SolveIk(arm.model(), X_above, ik);
      if (!above.exact())
        return Fail(SkillFailure::kOutOfReach, "the point above the target is out of reach");
      phase_end_s_ = arm.MoveClear(t, above.solutions.front(), obstacles_,
                                   options_.clearance_margin_m, options_.limits, &held_.X_EC);
      if (phase_end_s_ < 0) return Fail(SkillFailure::kNoMove, "no clear move above the target");
      X_above_ = X_above;
      CarryAroundOtherArm(ctx);
      phase_ = Phase::kTransfer;
      return SkillStatus::kRunning;
    }
    case Phase::kTransfer:
      // (A drop: the policy counts it, for every place that fails before
      // letting go.)
      if (b->place != BlockPlace::kHeld) {
        return Fail(SkillFailure::kNotHeld, "dropped on the way to the tower");
      }
      // The grip's offset, averaged over the samples while carried.
      if (b->samples_in_mean_E > 0) held_.X_EC.translation() = b->p_E_mean;
      if (!arm.Done(t)) {
        if (t - last_other_arm_check_s_ >= options_.other_arm_check_s - 1e-9)
          CarryAroundOtherArm(ctx);
        return SkillStatus::kRunning;
      }
      if (via_) {  // at the point on the way: the carry from here
        via_ = false;
        phase_ = Phase::kSetOff;
        return Step(ctx);
      }
      descent_target_ = first_descent_target_ = GripperTarget();
      if (!arm.MoveLine(t, descent_target_, options_.descend_duration_s)) {
        return Fail(SkillFailure::kNoMove, "no straight descent onto the target");
      }
      phase_ = Phase::kDescend;
      return SkillStatus::kRunning;
    case Phase::kDescend:
      return Descend(ctx, *b);
    case Phase::kRelease:
      return Release(ctx);
    case Phase::kRetreat:
      if (!arm.Done(t)) return SkillStatus::kRunning;
      // Noisier sensing needs more samples to see where the block came to
      // rest (BlockMemory::RestingCentreB): a longer wait, in proportion.
      phase_end_s_ = t + options_.verify_timeout_s * ctx.memory.noise_ratio();
      phase_ = Phase::kVerify;
      [[fallthrough]];
    case Phase::kVerify: {
      const bool fresh = b->latest.capture_time_s > release_time_s_ + options_.release_duration_s;
      const std::optional<Eigen::Vector3d> p_B = ctx.memory.RestingCentreB(*b);
      const double off = p_B ? (*p_B - p_B_target_).norm() : -1.0;
      if (fresh && p_B && b->place == options_.expected_place &&
          off < options_.placed_tolerance_m) {
        ++ctx.stats.places_succeeded;
        ctx.stats.placement_error_mm.push_back(1e3 * (*p_B - p_B_target_).head<2>().norm());
        return SkillStatus::kSucceeded;
      }
      if (t >= phase_end_s_) {
        return Fail(SkillFailure::kMisplaced,
                    p_B ? "the block is not where it was put (" + std::to_string(1e3 * off) +
                              " mm off, " + ToString(b->place) + ")"
                        : std::string("the block did not come to rest where it was put (") +
                              ToString(b->place) + ")");
      }
      return SkillStatus::kRunning;
    }
  }
  return Fail(SkillFailure::kUnknownPhase, "unknown phase");
}

}  // namespace lynxstack::control
