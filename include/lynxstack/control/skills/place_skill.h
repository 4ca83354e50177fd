#pragma once

// Placing a held block on the tower (the seed report's 1.4, with the centre
// taken from the measured top block, its 3.1.1): to a point above the
// target, straight down until the block's bottom is a hair above the top it
// lands on, open, straight up. The gripper's pose is the one that puts the
// block's centre (where the grip actually holds it, HeldBlock::X_EC) on the
// target. Success is judged from the sensing: after the release the block
// is seen in the goal, where it was put.

#include <Eigen/Geometry>
#include <vector>

#include "lynxstack/control/motion/clearance.h"
#include "lynxstack/control/skills/skill.h"
#include "lynxstack/ocp/point_to_point.h"

namespace lynxstack::control {

struct PlaceOptions {
  double approach_height_m = 0.03;  // the block's centre above the target
  double descend_duration_s = 0.25;
  double release_gap_m = 0.001;  // the block's bottom above the top it lands on
  double open_mm = 30.0;
  double release_duration_s = 0.15;
  double retreat_height_m = 0.04;
  double stacking_back_off_m = 0.04;  // the stacking grip's retreat, towards the base
  double retreat_duration_s = 0.2;
  double verify_timeout_s = 0.3;
  double placed_tolerance_m = 0.006;  // seen within this of the target
  double retarget_m = 0.0005;         // the descent follows the held block's offset past this
  double max_retarget_m = 0.003;      // ... by at most this much
  // Where the block must be seen after the release: the own goal (on the
  // tower), or a static platform (set down there for later).
  BlockPlace expected_place = BlockPlace::kOwnGoal;
  double clearance_margin_m = 0.01;
  MotionLimits limits;
  // With a point-to-point planner (the constructor's) and the other arm's
  // forecast: a carry that would meet it is planned round it
  // (around_other_arm.h), at its start and again every this often. The
  // planner starts and ends gripper down, so a carry in the stacking grip
  // that would meet the forecast at its start first moves (a closed form,
  // taken if clear of the forecast and of the columns) to a point on the
  // way with the grip as it is, via_back_m towards the own base and
  // via_up_m up, and sets off again from there. That is its only check: a
  // carry in the stacking grip is not checked again, from its start or
  // from the point on the way (no plan round the forecast could replace
  // it).
  double other_arm_check_s = 0.1;
  double via_back_m = 0.08;
  double via_up_m = 0.03;
};

class PlaceSkill : public Skill {
 public:
  // p_B_target: where the block's centre goes (base frame); R_BE_place the
  // gripper's rotation there, or the stacking grip (placement.h:
  // GripperPoseForBlock); obstacles to keep clear of on the way;
  // around_other_arm, if given, plans a carry round the other arm's
  // forecast (it must outlive the skill).
  PlaceSkill(const HeldBlock& held, const Eigen::Vector3d& p_B_target,
             const Eigen::Matrix3d& R_BE_place, bool stacking_grip, std::vector<Column> obstacles,
             const PlaceOptions& options = {},
             ocp::PointToPointPlanner* around_other_arm = nullptr);
  const char* name() const override { return "place"; }
  SkillStatus Step(SkillContext& ctx) override;
  // The gripper pose that puts the block at the target.
  Eigen::Isometry3d GripperTarget() const;
  // Whether the block was released (it is no longer held, whatever the outcome).
  bool released() const override { return released_; }
  std::string target() const override { return held_.name; }

 private:
  enum class Phase { kStart, kSetOff, kTransfer, kDescend, kRelease, kRetreat, kVerify };
  // Down onto the target, following the block as it settles in the grip;
  // then open.
  SkillStatus Descend(SkillContext& ctx, const RememberedBlock& b);
  // Once open: the way up and away.
  SkillStatus Release(SkillContext& ctx);
  // The carry to the point above the target, round the other arm if it
  // would meet its forecast.
  void CarryAroundOtherArm(SkillContext& ctx);
  // The stacking grip's: the move to the point on the way, if clear.
  void CarryViaPointOnTheWay(SkillContext& ctx);
  HeldBlock held_;
  Eigen::Vector3d p_B_target_;
  Eigen::Matrix3d R_BE_place_;
  bool stacking_grip_;
  std::vector<Column> obstacles_;
  PlaceOptions options_;
  ocp::PointToPointPlanner* around_other_arm_;
  Eigen::Isometry3d X_above_ = Eigen::Isometry3d::Identity();
  double last_other_arm_check_s_ = -1e9;
  bool via_ = false;        // on the way to the point on the way (kTransfer)
  bool via_tried_ = false;  // once a place
  Phase phase_ = Phase::kStart;
  double phase_end_s_ = 0.0;
  double release_time_s_ = 0.0;
  Eigen::Isometry3d descent_target_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d first_descent_target_ = Eigen::Isometry3d::Identity();
  bool released_ = false;
};

}  // namespace lynxstack::control
