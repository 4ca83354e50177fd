#pragma once

// Taking a block off the turning table: the tracker's prediction of the
// block (turntable_prediction.h), Ipopt's interception plan from the arm's
// reference state (ocp/interception.h: approach to a hover point moving
// with the block, descent onto it, co-moving while the fingers close), warm
// re-plans while approaching when the prediction of the grasp moves by more
// than a tolerance, then a lift straight up (pulled towards the base when
// straight up has no inverse kinematics). Success is judged from the
// sensing: after the lift the block is seen between the fingers, above the
// table.
//
// Re-plans happen on events, not every tick, within a budget: each costs
// milliseconds of Ipopt and shifts the grasp a little later.

#include <limits>
#include <string>
#include <vector>

#include "lynxstack/control/skills/skill.h"
#include "lynxstack/ocp/interception.h"

namespace lynxstack::control {

struct InterceptOptions {
  double replan_tolerance_m = 0.002;  // the predicted grasp moved this far
  double replan_min_interval_s = 0.1;
  int max_replans = 8;
  double replan_cutoff_s = 0.05;     // no re-plan later than this before the descent
  double abort_deviation_m = 0.008;  // a prediction this far off with no new plan: give up
  double squeeze_mm = -15.0;
  double open_mm = 30.0;
  double lift_height_m = 0.05;
  double lift_duration_s = 0.3;
  // With the other arm's forecast, the lift keeps clear of it to this long
  // after its end (InterceptSkill::Lift), pulled back if it must.
  double lift_clear_hold_s = 0.3;
  double verify_timeout_s = 0.3;
  double min_lifted_height_m = 0.02;  // above the table's blocks' centres
  // The other arm: with its forecast (OpponentView::forecasting) the plans
  // keep clear of its occupancy (OpponentView::occupancy,
  // arm_forecast.h), the lift from the grasp
  // included; every forecast_check_s of the approach the next
  // forecast_check_ahead_s of the plan (where the forecast is sharpest; the
  // later part is checked as it comes) are checked against the fresh
  // forecast and re-planned around it if they would come within the arm's
  // radii. If the re-plan cannot keep clear, the approach goes on as
  // planned while the meeting is more than forecast_abandon_within_s away
  // (checked again at the next forecast_check_s, on a fresher forecast:
  // an arm forecast to come often stops or turns first) and is abandoned
  // once it is nearer. Once the fingers close (co-moving, then the lift)
  // the forecast is not checked again: a meeting still over 0.3 s off at
  // the last check is gone into. (Abandoning then too was measured: 118.9
  // -> 107.0 a game against `seed` on exact, tuning seeds, no contact
  // either way; docs/notes/issue-36.md.) One that touched anything
  // (is_collided) with the other arm this near is abandoned too: the
  // report's 3.1.5. Without the forecast the skill is blind to the other
  // arm but for a touch and the race below.
  double forecast_check_s = 0.1;
  double forecast_check_ahead_s = 0.6;
  double forecast_abandon_within_s = 0.3;
  double opponent_contact_m = 0.15;
  // A race not to run: no approach starts while the other arm's gripper is
  // this close (horizontally) to the planned grasp (0: never refused). The
  // optimal policy sets it while the other arm races for the table's
  // blocks (race.h). Measured at the start of 238 approaches against the
  // seed policy (tuning seeds 1-30, exact sensing, both colours): with its
  // gripper within 5 cm of the grasp 5 % were lifted, 5 to 8 cm 42 %,
  // beyond 8 cm 94 %.
  double race_refused_within_m = 0.0;
  // A gripper lower than this goes up to it before the cold plan.
  double lift_first_z_m = 0.11;
  // A cold plan the planner ends infeasible (Ipopt's, or its own check of
  // the open fingers against the neighbours) or at its iteration limit is
  // tried once more after a lift to 1 cm above this height, when the
  // gripper is lower (LiftAboveFirst; once a skill). The approach is one
  // quintic, and a start that swings far round the base bows the
  // gripper's height along it (15 mm under the straight line half-way,
  // held-out 22031: at least 1.4 mm into the keep-out for every approach
  // duration, the approach point being only 5 mm above it). 0: never.
  double raise_on_infeasible_z_m = 0.16;
};

// An approach planned as one quintic cannot climb over the table from low
// beside it (ocp/interception.h): a gripper lower than min_z_m is first
// moved straight up to 1 cm above it (or up and towards the base). True if
// that move was started.
bool LiftAboveFirst(ArmMotion& arm, double t_s, double min_z_m, double duration_s);

class InterceptSkill : public Skill {
 public:
  // `planner` is the policy's (one per process: MUMPS). face_mask: the
  // faces preferred (InterceptionPlanner::Plan); any face if none of them
  // has a plan.
  InterceptSkill(std::string block, ocp::InterceptionPlanner& planner, unsigned face_mask,
                 const InterceptOptions& options = {});
  const char* name() const override { return "intercept"; }
  SkillStatus Step(SkillContext& ctx) override;
  std::string target() const override { return block_; }
  // The block as it was seen held after the lift, once it succeeded.
  const HeldBlock* taken() const override { return taken_ ? &held_ : nullptr; }
  int replans() const { return replans_; }
  // The planned grasp time (zero before a plan) and the block's predicted
  // centre then (base frame), for overlays.
  double t_grasp_s() const { return plan_.t_grasp_s(); }
  std::optional<Eigen::Vector3d> planned_grasp_B() const override;

 private:
  enum class Phase { kPlan, kLiftFirst, kApproach, kCoMove, kLift, kVerify };
  // The lift's end from the co-moving grasp's end, pulled towards the base.
  Eigen::Isometry3d LiftTarget(const LynxModel& model, const JointVector& q_end,
                               double pull_m) const;
  // Whether a straight lift (any pull) has IK from where the plan ends.
  bool LiftReachable(const LynxModel& model, const ocp::InterceptionPlan& plan) const;
  // The lift from the grasp, set on the arm: with the other arm's
  // occupancy, the least pull (kClearLiftPullsM) whose lift and a hold of
  // lift_clear_hold_s at its top keep clear of it, or none clear the one
  // that meets it last; otherwise the least pull that reaches
  // (kLiftPullsM). False if none reaches.
  bool Lift(SkillContext& ctx) const;
  // The first time before t_until the plan from t, and the straight lift
  // after it, comes within the own arm's radii of the other arm's forecast
  // occupancy (+infinity if never, or with none). (Straight, without the
  // hold: a plan refused for its hold cost more points than the pulled
  // lift's choice, docs/notes/issue-36.md.)
  double FirstContactS(const SkillContext& ctx, const ocp::InterceptionPlan& plan, double t_s,
                       double t_until_s = std::numeric_limits<double>::infinity()) const;
  // Plans (cold or warm) from the arm's reference at t; records the time.
  bool Solve(SkillContext& ctx, bool warm, SkillFailure* kind, std::string* why);
  // The phases with most to do: the first plan (or a lift first), and the
  // approach, re-planned as the prediction moves, until the fingers close.
  SkillStatus StepPlan(SkillContext& ctx);
  SkillStatus StepApproach(SkillContext& ctx);
  // The prediction of the block's centre at the plan's grasp time, base frame.
  bool PredictGrasp(const SkillContext& ctx, Eigen::Vector3d* p_B) const;

  std::string block_;
  ocp::InterceptionPlanner& planner_;
  unsigned face_mask_;
  InterceptOptions options_;
  Phase phase_ = Phase::kPlan;
  ocp::InterceptionPlan plan_;
  Eigen::Vector3d planned_grasp_B_ = Eigen::Vector3d::Zero();
  double last_plan_s_ = -1e9;
  double last_forecast_check_s_ = -1e9;
  int replans_ = 0;  // the block's re-plans (the forecast's are not counted)
  bool taken_ = false;
  bool lifted_first_ = false;
  bool raised_ = false;  // raise_on_infeasible_z_m's lift was tried
  ocp::PlanStatus last_status_ = ocp::PlanStatus::kSolved;  // the last Solve's planner status
  double phase_end_s_ = 0.0;
  HeldBlock held_;
};

}  // namespace lynxstack::control
