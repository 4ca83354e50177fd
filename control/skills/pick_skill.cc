#include "lynxstack/control/skills/pick_skill.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "lynxstack/control/motion/grasp_geometry.h"
#include "lynxstack/core/course_world.h"
#include "lynxstack/core/geometry.h"
#include "lynxstack/core/inverse_kinematics.h"

namespace lynxstack::control {

SkillStatus PlatformPickSkill::Step(SkillContext& ctx) {
  const double t = ctx.obs.t_s;
  ArmMotion& arm = ctx.arm;
  const RememberedBlock* b = ctx.memory.Find(held_.name);
  if (b == nullptr) return Fail(SkillFailure::kBlockUnseen, "the block was never seen");
  if (!started_) {
    started_ = true;
    ++ctx.stats.picks_attempted;
    block_z_before_ = b->X_BC.translation().z();
    arm.set_gripper_mm(pick_.open_mm);
  }
  switch (phase_) {
    case Phase::kApproach: {
      const SkillStatus s = Approach(ctx, *b);
      if (s != SkillStatus::kSucceeded) return s;
      arm.set_gripper_mm(pick_.squeeze_mm);
      phase_end_s_ = t + pick_.close_duration_s;
      phase_ = Phase::kClose;
      return SkillStatus::kRunning;
    }
    case Phase::kClose: {
      if (t < phase_end_s_) return SkillStatus::kRunning;
      Eigen::Isometry3d X_lift = grasp_pose();
      X_lift.translation().z() += pick_.lift_height_m;
      if (!arm.MoveLine(t, X_lift, pick_.lift_duration_s))
        return Fail(SkillFailure::kNoMove, "no straight lift");
      phase_ = Phase::kLift;
      return SkillStatus::kRunning;
    }
    case Phase::kLift:
      if (!arm.Done(t)) return SkillStatus::kRunning;
      phase_end_s_ = t + pick_.verify_timeout_s;
      phase_ = Phase::kVerify;
      [[fallthrough]];
    case Phase::kVerify:
      if (SeenHeldAbove(*b, phase_end_s_ - pick_.verify_timeout_s,
                        block_z_before_ + 0.5 * pick_.lift_height_m, &held_)) {
        ++ctx.stats.picks_succeeded;
        taken_ = true;
        return SkillStatus::kSucceeded;
      }
      if (t >= phase_end_s_)
        return Fail(SkillFailure::kNotHeld, "the block is not in the gripper after the lift");
      return SkillStatus::kRunning;
  }
  return Fail(SkillFailure::kUnknownPhase, "unknown phase");
}

TopPickSkill::TopPickSkill(std::string block, const Eigen::Isometry3d& X_BE_grasp,
                           const JointVector& q_grasp, std::vector<Column> obstacles,
                           const PickOptions& options)
    : PlatformPickSkill(std::move(block), options),
      X_BE_grasp_(X_BE_grasp),
      q_grasp_(q_grasp),
      obstacles_(std::move(obstacles)) {}

SkillStatus TopPickSkill::Approach(SkillContext& ctx, const RememberedBlock& b) {
  const double t = ctx.obs.t_s;
  ArmMotion& arm = ctx.arm;
  switch (phase_) {
    case Phase::kStart: {
      // From a static platform, or off the own goal (a rebuild).
      if (b.place != BlockPlace::kOwnStaticA && b.place != BlockPlace::kOwnStaticB &&
          b.place != BlockPlace::kOwnGoal) {
        return Fail(
            SkillFailure::kBlockMoved,
            std::string("the block is not at rest on the own side (") + ToString(b.place) + ")");
      }
      start_place_ = b.place;
      Eigen::Isometry3d X_hover = X_BE_grasp_;
      X_hover.translation().z() += pick().hover_height_m;
      IkOptions ik;
      ik.q_reference = q_grasp_;
      const IkResult hover = SolveIk(arm.model(), X_hover, ik);
      if (!hover.exact())
        return Fail(SkillFailure::kOutOfReach, "the hover point above the grasp is out of reach");
      if (arm.MoveClear(t, hover.solutions.front(), obstacles_, pick().clearance_margin_m,
                        pick().limits) >= 0) {
        phase_ = Phase::kHover;
        return SkillStatus::kRunning;
      }
      // Beside a stack taller than the hover point (a block of the goal
      // beside the tower) the move's last leg down to the hover can swing
      // into the stack's column. Then to a point straight above the hover,
      // every point of the gripper above every column, and down a vertical
      // line: the gripper's footprint is the hover's all the way, so if
      // the hover is clear of the columns, so is the line.
      if (PathClearance(arm.model(), JointPath::Hold(t, hover.solutions.front()), t, t,
                        obstacles_) < pick().clearance_margin_m) {
        return Fail(SkillFailure::kNoMove, "no clear move to the hover point");
      }
      double top = -std::numeric_limits<double>::infinity();
      for (const Column& c : obstacles_) top = std::max(top, c.top_z_m);
      double lowest = X_hover.translation().z();
      for (const Eigen::Vector3d& p : GripperPoints(arm.model(), hover.solutions.front())) {
        lowest = std::min(lowest, p.z());
      }
      X_high_ = X_hover;
      X_high_.translation().z() += std::max(0.0, top + 2 * pick().clearance_margin_m - lowest);
      const IkResult high = SolveIk(arm.model(), X_high_, ik);
      if (X_high_.translation().z() <= X_hover.translation().z()) {
        return Fail(SkillFailure::kNoMove, "no clear move to the hover point");
      }
      if (!high.exact()) {
        return Fail(SkillFailure::kNoMove,
                    "no clear move to the hover point (and above it out of reach)");
      }
      if (arm.MoveClear(t, high.solutions.front(), obstacles_, pick().clearance_margin_m,
                        pick().limits) < 0) {
        return Fail(SkillFailure::kNoMove, "no clear move to the hover point, nor to above it");
      }
      X_hover_ = X_hover;
      phase_ = Phase::kAbove;
      return SkillStatus::kRunning;
    }
    case Phase::kAbove: {
      if (!arm.Done(t)) return SkillStatus::kRunning;
      // As fast as the pick's descent (its hover height in its time).
      const double drop = X_high_.translation().z() - X_hover_.translation().z();
      if (!arm.MoveLine(t, X_hover_,
                        pick().descend_duration_s * std::max(1.0, drop / pick().hover_height_m))) {
        return Fail(SkillFailure::kNoMove, "no straight way down to the hover point");
      }
      phase_ = Phase::kHover;
      return SkillStatus::kRunning;
    }
    case Phase::kHover:
      if (b.place != start_place_) {
        return Fail(SkillFailure::kBlockMoved,
                    std::string("the block left its platform (now ") + ToString(b.place) + ")");
      }
      if (!arm.Done(t)) return SkillStatus::kRunning;
      if (!arm.MoveLine(t, X_BE_grasp_, pick().descend_duration_s)) {
        return Fail(SkillFailure::kNoMove, "no straight descent onto the grasp");
      }
      phase_ = Phase::kDescend;
      return SkillStatus::kRunning;
    case Phase::kDescend:
      return arm.Done(t) ? SkillStatus::kSucceeded : SkillStatus::kRunning;
  }
  return Fail(SkillFailure::kUnknownPhase, "unknown phase");
}

bool InSidePickSweep(const LynxModel& model, const Eigen::Vector3d& p_B_target,
                     const Eigen::Vector3d& p_B, const SidePickOptions& options) {
  const double half_diagonal = 0.5 * std::sqrt(2.0) * course::kBlockEdgeM;
  const GripperModel& g = model.gripper;
  const Eigen::Vector2d u = p_B_target.head<2>().normalized();
  const Eigen::Vector2d d = (p_B - p_B_target).head<2>();
  const double along = d.dot(u);
  const double across = std::abs(d.x() * u.y() - d.y() * u.x());
  return along > -(options.standoff_m + 0.5 * g.finger_length_m + half_diagonal) && along < 0.0 &&
         across < g.open_half_width_m + g.finger_thickness_m + half_diagonal;
}

SidePickSkill::SidePickSkill(std::string block, const Eigen::Vector3d& p_B_block,
                             std::vector<Column> obstacles, const SidePickOptions& options)
    : PlatformPickSkill(std::move(block), options.pick),
      obstacles_(std::move(obstacles)),
      options_(options) {
  const Eigen::Vector3d p = p_B_block + options.grasp_raise_m * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d in = Eigen::Vector3d(p.x(), p.y(), 0.0).normalized();
  X_BE_grasp_ = MakePose(StackingGripRotation(p), p);
  const Eigen::Vector3d s = p - options.standoff_m * in;
  X_BE_standoff_ = MakePose(StackingGripRotation(s), s);
}

SkillStatus SidePickSkill::Approach(SkillContext& ctx, const RememberedBlock&) {
  const double t = ctx.obs.t_s;
  ArmMotion& arm = ctx.arm;
  switch (phase_) {
    case Phase::kStart: {
      Eigen::Isometry3d X_above = X_BE_standoff_;
      X_above.translation().z() += options_.above_m;
      IkOptions ik;
      ik.q_reference = arm.ReferenceQ(t);
      const IkResult above = SolveIk(arm.model(), X_above, ik);
      if (!above.exact() || !SolveIk(arm.model(), X_BE_grasp_, ik).exact()) {
        return Fail(SkillFailure::kOutOfReach, "the side grasp or its way-points are out of reach");
      }
      if (arm.MoveClear(t, above.solutions.front(), obstacles_, pick().clearance_margin_m,
                        pick().limits) < 0) {
        return Fail(SkillFailure::kNoMove, "no clear move to the side approach");
      }
      phase_ = Phase::kAbove;
      return SkillStatus::kRunning;
    }
    case Phase::kAbove:
      if (!arm.Done(t)) return SkillStatus::kRunning;
      if (!arm.MoveLine(t, X_BE_standoff_, pick().descend_duration_s)) {
        return Fail(SkillFailure::kNoMove, "no way down to the side approach");
      }
      phase_ = Phase::kDown;
      return SkillStatus::kRunning;
    case Phase::kDown:
      if (!arm.Done(t)) return SkillStatus::kRunning;
      if (!arm.MoveLine(t, X_BE_grasp_, options_.move_in_duration_s))
        return Fail(SkillFailure::kNoMove, "no straight way in");
      phase_ = Phase::kIn;
      return SkillStatus::kRunning;
    case Phase::kIn:
      return arm.Done(t) ? SkillStatus::kSucceeded : SkillStatus::kRunning;
  }
  return Fail(SkillFailure::kUnknownPhase, "unknown phase");
}

}  // namespace lynxstack::control
