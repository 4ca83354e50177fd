#include "lynxstack/control/skills/intercept_skill.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <utility>

#include "lynxstack/control/belief/turntable_prediction.h"
#include "lynxstack/core/forward_kinematics.h"
#include "lynxstack/core/inverse_kinematics.h"

namespace lynxstack::control {

InterceptSkill::InterceptSkill(std::string block, ocp::InterceptionPlanner& planner,
                               unsigned face_mask, const InterceptOptions& options)
    : block_(std::move(block)), planner_(planner), face_mask_(face_mask), options_(options) {
  held_.name = block_;
}

namespace {

// Straight up from the co-moving grasp, or up and towards the base when
// straight up has no IK (the far side of the table).
constexpr double kLiftPullsM[] = {0.0, 0.02, 0.04};
// With the other arm's forecast, further back if that keeps clear of it:
// an interception near the table's centre lifts under an arm reaching over
// it from the other side, and 8 cm back is about a forearm's thickness and
// its margin (the held block rises 5 cm on every pull, along the line).
constexpr double kClearLiftPullsM[] = {0.0, 0.02, 0.04, 0.06, 0.08};

}  // namespace

bool LiftAboveFirst(ArmMotion& arm, double t_s, double min_z_m, double duration_s) {
  const Eigen::Isometry3d X = EndEffectorPose(arm.model(), arm.ReferenceQ(t_s));
  if (X.translation().z() >= min_z_m) return false;
  const Eigen::Vector3d back =
      -Eigen::Vector3d(X.translation().x(), X.translation().y(), 0).normalized();
  for (const double pull : {0.0, 0.03, 0.06}) {
    Eigen::Isometry3d X_up = X;
    X_up.translation().z() = min_z_m + 0.01;
    X_up.translation() += pull * back;
    if (arm.MoveLine(t_s, X_up, duration_s)) return true;
  }
  return false;
}

Eigen::Isometry3d InterceptSkill::LiftTarget(const LynxModel& model, const JointVector& q_end,
                                             double pull_m) const {
  Eigen::Isometry3d X = EndEffectorPose(model, q_end);
  const Eigen::Vector3d radial =
      Eigen::Vector3d(X.translation().x(), X.translation().y(), 0).normalized();
  X.translation() += options_.lift_height_m * Eigen::Vector3d::UnitZ() - pull_m * radial;
  return X;
}

bool InterceptSkill::LiftReachable(const LynxModel& model,
                                   const ocp::InterceptionPlan& plan) const {
  JointVector q_end, qd_end;
  plan.Sample(plan.t_end_s(), &q_end, &qd_end);
  // As ArmMotion::MoveLine will check it (its default knots and tolerance).
  const int n = std::max(1, int(std::ceil(options_.lift_duration_s / 0.04)));
  std::vector<JointVector> knots;
  for (const double pull : kLiftPullsM) {
    if (StraightLineKnots(model, q_end, LiftTarget(model, q_end, pull), n, 0.02, &knots))
      return true;
  }
  return false;
}

double InterceptSkill::FirstContactS(const SkillContext& ctx, const ocp::InterceptionPlan& plan,
                                     double t_s, double t_until_s) const {
  const ocp::ArmOccupancy* occupancy = ctx.opponent.occupancy();
  if (occupancy == nullptr) return std::numeric_limits<double>::infinity();
  const LynxModel& model = ctx.arm.model();
  const double t_plan = ocp::FirstArmContactS(
      model, *occupancy, std::max(t_s, plan.t0_s), std::min(plan.t_end_s(), t_until_s),
      [&plan](double t) {
        JointVector q, qd;
        plan.Sample(t, &q, &qd);
        return q;
      },
      0.0, options_.open_mm);
  if (std::isfinite(t_plan) || t_until_s <= plan.t_end_s()) return t_plan;
  // The lift, straight up (joints linear to its end: within millimetres of
  // the straight line over 5 cm).
  JointVector q_end, qd_end;
  plan.Sample(plan.t_end_s(), &q_end, &qd_end);
  IkOptions ik;
  ik.q_reference = q_end;
  const IkResult up = SolveIk(model, LiftTarget(model, q_end, 0.0), ik);
  if (!up.exact()) return std::numeric_limits<double>::infinity();
  const JointVector q_up = up.solutions.front();
  const double t0 = plan.t_end_s(), T = options_.lift_duration_s;
  // The fingers squeezed on the block: the pads no wider than it.
  return ocp::FirstArmContactS(
      model, *occupancy, t0, std::min(t0 + T, t_until_s),
      [&](double t) -> JointVector {
        return q_end + (q_up - q_end) * std::clamp((t - t0) / T, 0.0, 1.0);
      },
      0.0, options_.open_mm);
}

bool InterceptSkill::Lift(SkillContext& ctx) const {
  const double t = ctx.obs.t_s;
  ArmMotion& arm = ctx.arm;
  const JointVector q_grasp = arm.ReferenceQ(t);
  // Every try from the co-move's path as it was (a lift set by a try
  // would start the next at rest).
  const JointPath co_move = arm.path();
  const auto lift = [&](double pull) {
    arm.Follow(co_move);
    return arm.MoveLine(t, LiftTarget(arm.model(), q_grasp, pull), options_.lift_duration_s);
  };
  // With the other arm's forecast: the least pull towards the own base
  // whose lift, and a hold at its top while the carry sets off
  // (lift_clear_hold_s), keep clear of it; if none, the one that meets it
  // last. An interception's lift ends at the table's blocks, where an arm
  // above them (the swinger's forearm over the centre) comes down on a
  // wrist held there.
  const ocp::ArmOccupancy* occupancy = ctx.opponent.occupancy();
  if (occupancy != nullptr) {
    double best_pull = -1.0, best_meets = -1.0;
    for (const double pull : kClearLiftPullsM) {
      if (!lift(pull)) continue;
      const double t_end = arm.t_end_s() + options_.lift_clear_hold_s;
      const double meets = ocp::FirstArmContactS(
          arm.model(), *occupancy, t, t_end, [&arm](double s) { return arm.ReferenceQ(s); }, 0.0,
          options_.open_mm);
      if (!std::isfinite(meets)) return true;
      if (meets > best_meets + 1e-9) {  // (a tie: the lesser pull)
        best_pull = pull;
        best_meets = meets;
      }
    }
    if (best_pull >= 0.0 && lift(best_pull)) return true;
  }
  for (const double pull : kLiftPullsM) {
    if (lift(pull)) return true;
  }
  return false;
}

bool InterceptSkill::PredictGrasp(const SkillContext& ctx, Eigen::Vector3d* p_B) const {
  const estimators::TurntableEstimate& e = ctx.tracker.estimate();
  const estimators::BlockTrack* track = e.Find(block_);
  if (!ctx.tracker.has_estimate() || track == nullptr) return false;
  *p_B = BlockMotionInBase(e, *track, ctx.memory.X_BW()).Position(plan_.t_grasp_s());
  return true;
}

bool InterceptSkill::Solve(SkillContext& ctx, bool warm, SkillFailure* kind, std::string* why) {
  const double t = ctx.obs.t_s;
  last_status_ = ocp::PlanStatus::kInvalidInput;  // until the planner says
  const estimators::TurntableEstimate& e = ctx.tracker.estimate();
  const estimators::BlockTrack* track = e.Find(block_);
  if (!ctx.tracker.has_estimate() || track == nullptr) {
    *kind = SkillFailure::kBlockUnseen;
    *why = "the tracker has no estimate of the block";
    return false;
  }
  const Eigen::Isometry3d& X_BW = ctx.memory.X_BW();
  const ocp::TurntableBlockMotion motion = BlockMotionInBase(e, *track, X_BW);
  std::vector<ocp::TurntableBlockMotion> neighbours;
  for (const estimators::BlockTrack& other : e.tracks) {
    if (other.name != block_) neighbours.push_back(BlockMotionInBase(e, other, X_BW));
  }
  std::vector<const ocp::BlockMotion*> others;
  for (const auto& n : neighbours) others.push_back(&n);
  JointVector q0, qd0;
  ctx.arm.Reference(t, &q0, &qd0);
  const auto start = std::chrono::steady_clock::now();
  // A plan must end where the lift reaches (at the far side of the table
  // the wrist can end co-moving at a joint limit with no lift from there:
  // the fingers would let the block go on the table).
  const ocp::ArmOccupancy* other_arm = ctx.opponent.occupancy();
  ocp::InterceptionResult r =
      warm ? planner_.Replan(q0, qd0, t, motion, others, other_arm)
           : planner_.Plan(q0, qd0, t, motion, others, face_mask_, other_arm);
  bool no_lift = r.ok() && !LiftReachable(ctx.arm.model(), r.plan);
  // The preferred faces (the white face's) may all be blocked: any face then.
  if (!warm && (!r.ok() || no_lift) && face_mask_ != ocp::kAllFaces) {
    r = planner_.Plan(q0, qd0, t, motion, others, ocp::kAllFaces, other_arm);
    no_lift = r.ok() && !LiftReachable(ctx.arm.model(), r.plan);
  }
  last_status_ = r.status;
  RecordSolve(
      ctx.stats, warm ? "interception_replan" : "interception",
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count(),
      r.ok());
  last_plan_s_ = t;
  if (!r.ok()) {
    *kind = r.status == ocp::PlanStatus::kBlockedByOtherArm ? SkillFailure::kOtherArmInTheWay
                                                            : SkillFailure::kNoPlan;
    *why = std::string("interception plan: ") + ocp::ToString(r.status) + " (" + r.message + ")";
    return false;
  }
  if (no_lift) {
    *kind = SkillFailure::kNoPlan;
    *why = "interception plan: no lift from where it ends";
    return false;
  }
  if (std::isfinite(FirstContactS(ctx, r.plan, t))) {
    *kind = SkillFailure::kOtherArmInTheWay;
    *why = "interception plan: the lift would meet the other arm's forecast";
    return false;
  }
  plan_ = r.plan;
  planned_grasp_B_ = motion.Position(plan_.t_grasp_s());
  ctx.arm.Follow(JointPath::FromPlan(plan_));
  return true;
}

std::optional<Eigen::Vector3d> InterceptSkill::planned_grasp_B() const {
  // From the plan until the fingers close on the block.
  if (phase_ == Phase::kApproach || phase_ == Phase::kCoMove) return planned_grasp_B_;
  return std::nullopt;
}

SkillStatus InterceptSkill::StepPlan(SkillContext& ctx) {
  const double t = ctx.obs.t_s;
  ArmMotion& arm = ctx.arm;
  SkillFailure kind = SkillFailure::kNone;
  std::string why;
  arm.set_gripper_mm(options_.open_mm);
  planner_.Reset();
  // The approach is one quintic: from low over or beside the table it
  // cannot climb over it (ocp/interception.h), and Ipopt spends its
  // iterations finding that out. A low start goes up first (straight up,
  // or up and towards the base), once.
  if (!lifted_first_) {
    lifted_first_ = true;
    if (LiftAboveFirst(arm, t, options_.lift_first_z_m, options_.lift_duration_s)) {
      phase_ = Phase::kLiftFirst;
      return SkillStatus::kRunning;
    }
  }
  if (!Solve(ctx, /*warm=*/false, &kind, &why)) {
    const bool solver_failed = last_status_ == ocp::PlanStatus::kInfeasible ||
                               last_status_ == ocp::PlanStatus::kIterationLimit;
    if (solver_failed && !raised_ && options_.raise_on_infeasible_z_m > 0.0) {
      raised_ = true;
      if (LiftAboveFirst(arm, t, options_.raise_on_infeasible_z_m, options_.lift_duration_s)) {
        phase_ = Phase::kLiftFirst;
        return SkillStatus::kRunning;
      }
    }
    return Fail(kind, why);
  }
  const double race_m = options_.race_refused_within_m;
  if (race_m > 0.0 && ctx.opponent.active() &&
      (ctx.opponent.gripper_B() - planned_grasp_B_).head<2>().norm() < race_m) {
    return Fail(SkillFailure::kRaceRefused,
                "the opponent's gripper is at the grasp (a race not to run)");
  }
  last_forecast_check_s_ = t;
  ++ctx.stats.interceptions_attempted;
  phase_ = Phase::kApproach;
  return SkillStatus::kRunning;
}

SkillStatus InterceptSkill::StepApproach(SkillContext& ctx) {
  const double t = ctx.obs.t_s;
  ArmMotion& arm = ctx.arm;
  Eigen::Vector3d predicted;
  if (!PredictGrasp(ctx, &predicted))
    return Fail(SkillFailure::kBlockUnseen, "the tracker lost the block");
  // is_collided() says only that the arm touched something: taken as
  // the opponent when its arm is near, before the fingers come down.
  const Eigen::Vector3d p_E = EndEffectorPose(arm.model(), ctx.obs.own.q).translation();
  if (ctx.obs.collided && t < plan_.t_approach_s() &&
      ctx.opponent.DistanceTo(p_E) < options_.opponent_contact_m) {
    ++ctx.stats.collisions;
    return Fail(SkillFailure::kBackedOff, "collided with the opponent on the approach");
  }
  // The rest of the plan against the fresh forecast: re-planned around the
  // other arm if it would meet it; abandoned if that cannot keep clear and
  // the meeting is near. The forecast's re-plans are not counted against
  // max_replans (the block's own: an approach going on past a meeting
  // forecast would spend them every check).
  if (ctx.opponent.forecasting() &&
      t - last_forecast_check_s_ >= options_.forecast_check_s - 1e-9) {
    last_forecast_check_s_ = t;
    const double t_meet = FirstContactS(ctx, plan_, t, t + options_.forecast_check_ahead_s);
    if (std::isfinite(t_meet)) {
      SkillFailure kind = SkillFailure::kNone;
      std::string why;
      const bool kept_clear = t < plan_.t_approach_s() && Solve(ctx, /*warm=*/true, &kind, &why);
      if (!kept_clear && t_meet < t + options_.forecast_abandon_within_s) {
        return Fail(SkillFailure::kBackedOff,
                    "the re-planned approach cannot keep clear of the other arm's forecast");
      }
    }
  }
  const double deviation = (predicted - planned_grasp_B_).norm();
  const bool may_replan = t < plan_.t_approach_s() - options_.replan_cutoff_s &&
                          replans_ < options_.max_replans &&
                          t - last_plan_s_ >= options_.replan_min_interval_s;
  if (deviation > options_.replan_tolerance_m && may_replan) {
    SkillFailure kind = SkillFailure::kNone;
    std::string why;
    ++replans_;
    if (!Solve(ctx, /*warm=*/true, &kind, &why) && deviation > options_.abort_deviation_m) {
      return Fail(kind, why);
    }
  } else if (deviation > options_.abort_deviation_m && t < plan_.t_approach_s()) {
    return Fail(
        SkillFailure::kBlockMoved,
        "the prediction moved " + std::to_string(1e3 * deviation) + " mm with no re-plan left");
  }
  if (t < plan_.t_grasp_s()) return SkillStatus::kRunning;
  arm.set_gripper_mm(options_.squeeze_mm);
  ++ctx.stats.interceptions_closed;
  phase_ = Phase::kCoMove;
  return Step(ctx);  // co-moving from this tick
}

SkillStatus InterceptSkill::Step(SkillContext& ctx) {
  const double t = ctx.obs.t_s;
  ArmMotion& arm = ctx.arm;
  switch (phase_) {
    case Phase::kPlan:
      return StepPlan(ctx);
    case Phase::kLiftFirst:
      if (!arm.Done(t)) return SkillStatus::kRunning;
      phase_ = Phase::kPlan;
      return Step(ctx);
    case Phase::kApproach:
      return StepApproach(ctx);
    case Phase::kCoMove: {
      if (t < plan_.t_end_s()) return SkillStatus::kRunning;
      if (!Lift(ctx)) return Fail(SkillFailure::kNoMove, "no lift from the grasp");
      phase_ = Phase::kLift;
      return SkillStatus::kRunning;
    }
    case Phase::kLift:
      if (!arm.Done(t)) return SkillStatus::kRunning;
      phase_end_s_ = t + options_.verify_timeout_s;
      phase_ = Phase::kVerify;
      [[fallthrough]];
    case Phase::kVerify: {
      const RememberedBlock* b = ctx.memory.Find(block_);
      if (b != nullptr && SeenHeldAbove(*b, phase_end_s_ - options_.verify_timeout_s,
                                        course::kTurntableTopZM + 0.5 * course::kBlockEdgeM +
                                            options_.min_lifted_height_m,
                                        &held_)) {
        ++ctx.stats.interceptions_succeeded;
        taken_ = true;
        return SkillStatus::kSucceeded;
      }
      if (t >= phase_end_s_)
        return Fail(SkillFailure::kNotHeld, "the block is not in the gripper after the lift");
      return SkillStatus::kRunning;
    }
  }
  return Fail(SkillFailure::kUnknownPhase, "unknown phase");
}

}  // namespace lynxstack::control
