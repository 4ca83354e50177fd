#pragma once

// Pushing a turntable block apart from a cluster (nudge.h says which and
// where): Ipopt's interception plan brings the closed gripper down beside
// the block's face, `standoff` short of it, moving with the table (the plan
// aims at that point as if it were a block: it rides the table too); then
// joint knots by inverse kinematics, every 40 ms, move the gripper along the
// face normal in the table's turning frame (slowly: the block slides on
// the table, friction 0.6, pushed 5 mm above its base it does not tip),
// back it off a few millimetres and lift it, still turning with the table.
// Success is judged from the sensing: the block seen at least half the push
// away from where the table alone would have carried it.

#include <string>
#include <vector>

#include "lynxstack/control/skills/nudge.h"
#include "lynxstack/control/skills/skill.h"
#include "lynxstack/core/turntable_motion.h"
#include "lynxstack/ocp/interception.h"

namespace lynxstack::control {

struct NudgeSkillOptions {
  NudgeOptions nudge;
  double push_speed_m_per_s = 0.04;  // in the table's frame
  double min_push_duration_s = 0.3;
  double back_off_m = 0.005;
  double back_off_duration_s = 0.2;
  double lift_m = 0.04;
  double lift_duration_s = 0.3;
  double knot_dt_s = 0.04;
  double max_orientation_error_rad = 0.02;
  double max_knot_step_rad = 0.3;  // a joint jumping more between knots: a wrist flip
  double verify_timeout_s = 0.3;
  // The nudge's own look at the other arm (its plan has no occupancy): no
  // approach with the opponent's arm this near the gripper or the push,
  // and none with its gripper this near the block.
  double opponent_abort_m = 0.06;
  double opponent_race_m = 0.08;
  double lift_first_z_m = 0.11;
};

class NudgeSkill : public Skill {
 public:
  // `planner` is the policy's (one per process: MUMPS).
  NudgeSkill(Nudge nudge, ocp::InterceptionPlanner& planner, const NudgeSkillOptions& options = {});
  const char* name() const override { return "nudge"; }
  SkillStatus Step(SkillContext& ctx) override;
  std::string target() const override { return nudge_.block; }

 private:
  enum class Phase { kPlan, kLiftFirst, kPush, kVerify };
  // Plans the approach and appends the push; false (and why) if either fails.
  bool Plan(SkillContext& ctx, SkillFailure* kind, std::string* why);
  // The approach, then the push, the back-off and the lift along the table
  // (knots by inverse kinematics), as the arm's path.
  bool FollowWithPush(SkillContext& ctx, const ocp::InterceptionPlan& approach,
                      const ocp::TurntableBlockMotion& start_B, SkillFailure* kind,
                      std::string* why);

  Nudge nudge_;
  ocp::InterceptionPlanner& planner_;
  NudgeSkillOptions options_;
  Phase phase_ = Phase::kPlan;
  bool lifted_first_ = false;
  double t_push_s_ = 0.0;  // the push starts (the plan's co-moving end)
  double t_end_s_ = 0.0;
  Eigen::Vector3d p_push_B_ = Eigen::Vector3d::Zero();  // where the push starts
  TurntableMotion block_W_;  // the block as the table alone would carry it
};

}  // namespace lynxstack::control
