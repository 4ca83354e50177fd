#include "lynxstack/control/skills/nudge_skill.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <utility>

#include "lynxstack/control/belief/turntable_prediction.h"
#include "lynxstack/control/skills/intercept_skill.h"
#include "lynxstack/core/forward_kinematics.h"
#include "lynxstack/core/inverse_kinematics.h"

namespace lynxstack::control {
namespace {

// Rest-to-rest quintic time scaling on [0, 1].
double Blend(double tau) { return tau * tau * tau * (10.0 - 15.0 * tau + 6.0 * tau * tau); }

// The fingers' axis along the push: faces 0 and 2 of the target, whose yaw
// is the push's heading (ocp::kAllFaces' bits).
constexpr unsigned kAlongPush = 0x5;

}  // namespace

NudgeSkill::NudgeSkill(Nudge nudge, ocp::InterceptionPlanner& planner,
                       const NudgeSkillOptions& options)
    : nudge_(std::move(nudge)), planner_(planner), options_(options) {}

bool NudgeSkill::FollowWithPush(SkillContext& ctx, const ocp::InterceptionPlan& approach,
                                const ocp::TurntableBlockMotion& start_B, SkillFailure* kind,
                                std::string* why) {
  const LynxModel& model = ctx.arm.model();
  // The push, the back-off and the lift as offsets in the table's frame:
  // s along the push direction, z up, over consecutive spans.
  struct Span {
    double duration_s, s0, s1, z0, z1;
  };
  const double travel = options_.nudge.standoff_m + nudge_.distance_m;
  const double back = travel - options_.back_off_m;
  const Span spans[] = {
      {std::max(options_.min_push_duration_s, travel / options_.push_speed_m_per_s), 0.0, travel,
       0.0, 0.0},
      {options_.back_off_duration_s, travel, back, 0.0, 0.0},
      {options_.lift_duration_s, back, back, 0.0, options_.lift_m}};
  const double t_push = approach.t_end_s();
  JointVector q_end, qd_end;
  approach.Sample(t_push, &q_end, &qd_end);
  const Eigen::Matrix3d R_end = EndEffectorPose(model, q_end).linear();
  const double omega = start_B.YawRate(t_push);

  std::vector<double> times = {t_push};
  std::vector<JointVector> knots = {q_end};
  double t_span = t_push;
  IkOptions ik;
  for (const Span& span : spans) {
    const int n = std::max(1, int(std::ceil(span.duration_s / options_.knot_dt_s)));
    for (int k = 1; k <= n; ++k) {
      const double tk = t_span + span.duration_s * double(k) / n;
      const double b = Blend(double(k) / n);
      const double yaw = start_B.Yaw(tk);
      Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
      X.linear() = Eigen::AngleAxisd(omega * (tk - t_push), Eigen::Vector3d::UnitZ()) * R_end;
      X.translation() =
          start_B.Position(tk) +
          (span.s0 + b * (span.s1 - span.s0)) * Eigen::Vector3d(std::cos(yaw), std::sin(yaw), 0.0) +
          (span.z0 + b * (span.z1 - span.z0)) * Eigen::Vector3d::UnitZ();
      ik.q_reference = knots.back();
      const IkResult sol = SolveIk(model, X, ik);
      if (!sol.has_solution() || sol.orientation_error_rad > options_.max_orientation_error_rad ||
          (sol.solutions.front() - knots.back()).cwiseAbs().maxCoeff() >
              options_.max_knot_step_rad) {
        *kind = SkillFailure::kOutOfReach;
        *why = "nudge: no inverse kinematics along the push";
        return false;
      }
      knots.push_back(sol.solutions.front());
      times.push_back(tk);
    }
    t_span += span.duration_s;
  }
  JointPath path = JointPath::FromPlan(approach);
  for (std::size_t k = 1; k < knots.size(); ++k) {
    const JointVector v =
        k + 1 == knots.size()
            ? JointVector::Zero()
            : JointVector((knots[k + 1] - knots[k - 1]) / (times[k + 1] - times[k - 1]));
    path.Append(knots[k], v, times[k] - times[k - 1]);
  }
  ctx.arm.Follow(path);
  t_push_s_ = t_push;
  t_end_s_ = times.back();
  p_push_B_ = start_B.Position(t_push);
  return true;
}

bool NudgeSkill::Plan(SkillContext& ctx, SkillFailure* kind, std::string* why) {
  const double t = ctx.obs.t_s;
  const estimators::TurntableEstimate& e = ctx.tracker.estimate();
  const estimators::BlockTrack* track = e.Find(nudge_.block);
  if (!ctx.tracker.has_estimate() || track == nullptr) {
    *kind = SkillFailure::kBlockUnseen;
    *why = "the tracker has no estimate of the block";
    return false;
  }
  const LynxModel& model = ctx.arm.model();
  block_W_ = e.Motion(*track);
  // Where the gripper starts the push, at t_ref: a point riding the table
  // like a block, whose yaw is the push's heading.
  // (Its face, as the track's yaw is now referred: the face normal nearest
  // the decision's heading carried on by the table.)
  const double heading_now =
      nudge_.heading_W_rad + e.omega_rad_per_s * (t - nudge_.t_s) - block_W_.Yaw(t);
  const double face = std::round(heading_now / (M_PI / 2));
  const double push_yaw = track->yaw_rad + face * M_PI / 2;
  const Eigen::Vector2d u(std::cos(push_yaw), std::sin(push_yaw));
  const Eigen::Vector2d p_ref = e.Position(*track, e.t_ref_s).head<2>();
  const Eigen::Vector2d q_ref =
      PushContactPoint(model.gripper, options_.nudge, p_ref, u) - options_.nudge.standoff_m * u;
  const Eigen::Vector2d r = q_ref - e.center_m;
  const estimators::BlockTrack start{nudge_.block, r.norm(), std::atan2(r.y(), r.x()), push_yaw};
  const ocp::TurntableBlockMotion start_B = BlockMotionInBase(e, start, ctx.memory.X_BW());

  JointVector q0, qd0;
  ctx.arm.Reference(t, &q0, &qd0);
  planner_.Reset();
  const auto t0 = std::chrono::steady_clock::now();
  const ocp::InterceptionResult plan = planner_.Plan(q0, qd0, t, start_B, {}, kAlongPush);
  RecordSolve(
      ctx.stats, "nudge",
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count(),
      plan.ok());
  if (!plan.ok()) {
    *kind = SkillFailure::kNoPlan;
    *why = std::string("nudge plan: ") + ocp::ToString(plan.status) + " (" + plan.message + ")";
    return false;
  }

  return FollowWithPush(ctx, plan.plan, start_B, kind, why);
}

SkillStatus NudgeSkill::Step(SkillContext& ctx) {
  const double t = ctx.obs.t_s;
  ArmMotion& arm = ctx.arm;
  switch (phase_) {
    case Phase::kPlan: {
      arm.set_gripper_mm(options_.nudge.closed_mm);
      if (!lifted_first_) {
        lifted_first_ = true;
        if (LiftAboveFirst(arm, t, options_.lift_first_z_m, options_.lift_duration_s)) {
          phase_ = Phase::kLiftFirst;
          return SkillStatus::kRunning;
        }
      }
      const RememberedBlock* b = ctx.memory.Find(nudge_.block);
      if (b != nullptr && ctx.opponent.active() &&
          (ctx.opponent.gripper_B() - b->X_BC.translation()).head<2>().norm() <
              options_.opponent_race_m) {
        return Fail(SkillFailure::kOpponentAhead, "the opponent's gripper is at the block");
      }
      SkillFailure kind = SkillFailure::kNone;
      std::string why;
      if (!Plan(ctx, &kind, &why)) return Fail(kind, why);
      ++ctx.stats.nudges_attempted;
      phase_ = Phase::kPush;
      return SkillStatus::kRunning;
    }
    case Phase::kLiftFirst:
      if (!arm.Done(t)) return SkillStatus::kRunning;
      phase_ = Phase::kPlan;
      return Step(ctx);
    case Phase::kPush: {
      if (t < t_push_s_) {
        const Eigen::Vector3d p_E = EndEffectorPose(arm.model(), ctx.obs.own.q).translation();
        if (std::min(ctx.opponent.DistanceTo(p_E), ctx.opponent.DistanceTo(p_push_B_)) <
            options_.opponent_abort_m) {
          return Fail(SkillFailure::kBackedOff, "the opponent's arm came close");
        }
      }
      if (t < t_end_s_) return SkillStatus::kRunning;
      phase_ = Phase::kVerify;
      [[fallthrough]];
    }
    case Phase::kVerify: {
      const RememberedBlock* b = ctx.memory.Find(nudge_.block);
      if (b != nullptr && b->latest.capture_time_s >= t_end_s_) {
        const Eigen::Vector3d p = b->latest.X_WB.translation();
        const double moved = (p - block_W_.Position(b->latest.capture_time_s)).head<2>().norm();
        if (moved < 0.5 * nudge_.distance_m) {
          return Fail(SkillFailure::kBlockMoved, "the block moved " + std::to_string(1e3 * moved) +
                                                     " mm of " +
                                                     std::to_string(1e3 * nudge_.distance_m));
        }
        if (b->place != BlockPlace::kTurntable)
          return Fail(SkillFailure::kBlockMoved, "the block left the table");
        ++ctx.stats.nudges_succeeded;
        return SkillStatus::kSucceeded;
      }
      if (t >= t_end_s_ + options_.verify_timeout_s)
        return Fail(SkillFailure::kBlockUnseen, "the block is not seen");
      return SkillStatus::kRunning;
    }
  }
  return Fail(SkillFailure::kUnknownPhase, "unknown phase");
}

}  // namespace lynxstack::control
