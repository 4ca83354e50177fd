#pragma once

// Picking a block that rests on a platform, from above (the seed report's
// 1.2.2): to a hover point above the grasp, straight down onto it, squeeze,
// straight up. Success is judged from the sensing: after the lift the block
// is seen between the fingers (where the gripper was when the frame was
// captured) and above where it was.

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "lynxstack/control/clearance.h"
#include "lynxstack/control/skill.h"

namespace lynxstack::control {

struct PickOptions {
  double hover_height_m = 0.04;     // above the grasp
  double descend_duration_s = 0.25;
  double squeeze_mm = -15.0;        // gripper command while holding
  double open_mm = 30.0;
  double close_duration_s = 0.2;
  double lift_height_m = 0.05;
  double lift_duration_s = 0.25;
  double verify_timeout_s = 0.3;    // after the lift, for the sensing latency
  double clearance_margin_m = 0.01;
  MotionLimits limits;
};

class TopPickSkill : public Skill {
 public:
  // X_BE_grasp: the grasp (gripper-down, at the block, base frame), q_grasp
  // its configuration; obstacles: the columns to keep clear of on the way.
  TopPickSkill(std::string block, const Eigen::Isometry3d& X_BE_grasp, const JointVector& q_grasp,
               std::vector<Column> obstacles, const PickOptions& options = {});
  const char* name() const override { return "top_pick"; }
  SkillStatus Step(SkillContext& ctx) override;
  const HeldBlock& held() const { return held_; }
  const std::string& block() const { return block_; }
  std::string target() const override { return block_; }

 private:
  enum class Phase { kStart, kApproach, kDescend, kClose, kLift, kVerify };
  std::string block_;
  Eigen::Isometry3d X_BE_grasp_;
  JointVector q_grasp_;
  std::vector<Column> obstacles_;
  PickOptions options_;
  Phase phase_ = Phase::kStart;
  double phase_end_s_ = 0.0;
  double block_z_before_ = 0.0;
  HeldBlock held_;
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
  double standoff_m = 0.05;         // the point short of the block, along the approach
  double above_m = 0.04;            // the way-point above that
  double grasp_raise_m = 0.004;     // above the block's centre: the palm clears the plate
  double move_in_duration_s = 0.4;
  PickOptions pick;                 // squeeze, lift, verify
};

class SidePickSkill : public Skill {
 public:
  SidePickSkill(std::string block, const Eigen::Vector3d& p_B_block, std::vector<Column> obstacles,
                const SidePickOptions& options = {});
  const char* name() const override { return "side_pick"; }
  SkillStatus Step(SkillContext& ctx) override;
  const HeldBlock& held() const { return held_; }
  std::string target() const override { return block_; }
  // The gripper's pose at the grasp (base frame).
  const Eigen::Isometry3d& grasp() const { return X_BE_grasp_; }

 private:
  enum class Phase { kStart, kAbove, kDown, kIn, kClose, kLift, kVerify };
  std::string block_;
  Eigen::Isometry3d X_BE_grasp_, X_BE_standoff_;
  std::vector<Column> obstacles_;
  SidePickOptions options_;
  Phase phase_ = Phase::kStart;
  double phase_end_s_ = 0.0;
  double block_z_before_ = 0.0;
  HeldBlock held_;
};

}  // namespace lynxstack::control
