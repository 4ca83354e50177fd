#pragma once

// Picking a block that rests on a platform (or on the own goal plate, to
// rebuild a fallen tower), from above (the seed report's
// 1.2.2): to a hover point above the grasp, straight down onto it, squeeze,
// straight up. Success is judged from the sensing: after the lift the block
// is seen between the fingers (where the gripper was when the frame was
// captured) and above where it was.

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "lynxstack/control/motion/clearance.h"
#include "lynxstack/control/skills/skill.h"

namespace lynxstack::control {

struct PickOptions {
  double hover_height_m = 0.04;  // above the grasp
  double descend_duration_s = 0.25;
  double squeeze_mm = -15.0;  // gripper command while holding
  double open_mm = 30.0;
  double close_duration_s = 0.2;
  double lift_height_m = 0.05;
  double lift_duration_s = 0.25;
  double verify_timeout_s = 0.3;  // after the lift, for the sensing latency
  double clearance_margin_m = 0.01;
  MotionLimits limits;
};

// What the two picks share: once the gripper is at the grasp, squeeze,
// lift straight up, and check that the block came with it (a frame
// captured after the lift shows it between the fingers, raised).
class PlatformPickSkill : public Skill {
 public:
  SkillStatus Step(SkillContext& ctx) final;
  // The block as it was seen held after the lift, once the pick succeeded.
  const HeldBlock* taken() const override { return taken_ ? &held_ : nullptr; }
  const std::string& block() const { return held_.name; }
  std::string target() const override { return held_.name; }

 protected:
  PlatformPickSkill(std::string block, const PickOptions& pick) : pick_(pick) {
    held_.name = std::move(block);
  }
  // The way to the grasp, stepped each tick until it returns kSucceeded
  // (the gripper is at grasp_pose()) or fails.
  virtual SkillStatus Approach(SkillContext& ctx, const RememberedBlock& b) = 0;
  virtual const Eigen::Isometry3d& grasp_pose() const = 0;
  const PickOptions& pick() const { return pick_; }

 private:
  enum class Phase { kApproach, kClose, kLift, kVerify };
  PickOptions pick_;
  Phase phase_ = Phase::kApproach;
  bool started_ = false;
  double phase_end_s_ = 0.0;
  double block_z_before_ = 0.0;
  HeldBlock held_;
  bool taken_ = false;
};

class TopPickSkill : public PlatformPickSkill {
 public:
  // X_BE_grasp: the grasp (gripper-down, at the block, base frame), q_grasp
  // its configuration; obstacles: the columns to keep clear of on the way.
  TopPickSkill(std::string block, const Eigen::Isometry3d& X_BE_grasp, const JointVector& q_grasp,
               std::vector<Column> obstacles, const PickOptions& options = {});
  const char* name() const override { return "top_pick"; }

 private:
  SkillStatus Approach(SkillContext& ctx, const RememberedBlock& b) override;
  const Eigen::Isometry3d& grasp_pose() const override { return X_BE_grasp_; }
  // kAbove: on the way to a point straight above the hover point, when the
  // direct move there is not clear.
  enum class Phase { kStart, kAbove, kHover, kDescend };
  Eigen::Isometry3d X_BE_grasp_;
  Eigen::Isometry3d X_hover_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d X_high_ = Eigen::Isometry3d::Identity();
  JointVector q_grasp_;
  std::vector<Column> obstacles_;
  Phase phase_ = Phase::kStart;
  BlockPlace start_place_ = BlockPlace::kOwnStaticA;  // where the block was at the start
};

// Picking a block the gripper cannot reach from above (beyond the wrist's
// reach, the far corner of static A) from the side, through way-points, as
// the seed report's 3.1.4 proposes: the gripper horizontal along the
// direction from the base axis to the block, y_E up (the stacking grip),
// first above a point short of the block, down to the block's height there,
// straight in, squeeze, straight up. The pads close on two vertical faces;
// a block turned off square is turned square by the squeeze (up to some
// 35 degrees, where the squeeze on its edges jams it: docs/ARCHITECTURE.md).
// The block keeps its up face: white up stays up under the stacking grip.
struct SidePickOptions {
  double standoff_m = 0.05;      // the point short of the block, along the approach
  double above_m = 0.04;         // the way-point above that
  double grasp_raise_m = 0.004;  // above the block's centre: the palm clears the plate
  double move_in_duration_s = 0.4;
  PickOptions pick;  // squeeze, lift, verify
};

// Whether a block centred at p_B lies in the way of a side pick of the
// block at p_B_target (base frame, judged horizontally): between the
// stand-off point and the target, where the open fingers come down and
// move in. Along the approach u (base axis to target): from the pads'
// far ends at the stand-off to the target's centre, less a block's
// half-diagonal; across it: within the open fingers' outer faces plus a
// block's half-diagonal. (Blocks beside the target itself are the 35 mm
// free radius's.)
bool InSidePickSweep(const LynxModel& model, const Eigen::Vector3d& p_B_target,
                     const Eigen::Vector3d& p_B, const SidePickOptions& options = {});

class SidePickSkill : public PlatformPickSkill {
 public:
  SidePickSkill(std::string block, const Eigen::Vector3d& p_B_block, std::vector<Column> obstacles,
                const SidePickOptions& options = {});
  const char* name() const override { return "side_pick"; }
  // The gripper's pose at the grasp (base frame).
  const Eigen::Isometry3d& grasp() const { return X_BE_grasp_; }

 private:
  SkillStatus Approach(SkillContext& ctx, const RememberedBlock& b) override;
  const Eigen::Isometry3d& grasp_pose() const override { return X_BE_grasp_; }
  enum class Phase { kStart, kAbove, kDown, kIn };
  Eigen::Isometry3d X_BE_grasp_, X_BE_standoff_;
  std::vector<Column> obstacles_;
  SidePickOptions options_;
  Phase phase_ = Phase::kStart;
};

}  // namespace lynxstack::control
