#include "lynxstack/control/skills/seed_skills.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "lynxstack/control/belief/tower.h"
#include "lynxstack/control/motion/grasp_geometry.h"
#include "lynxstack/core/cube_grasps.h"
#include "lynxstack/core/forward_kinematics.h"
#include "lynxstack/core/geometry.h"
#include "lynxstack/core/inverse_kinematics.h"

namespace lynxstack::control {
namespace {

// command(): the set-point q from now on.
void Command(ArmMotion& arm, double t, const JointVector& q) { arm.Follow(JointPath::Hold(t, q)); }

// set_pos(): from the measured configuration to q in way-points one a tick
// (a straight line in joint space at constant speed), as many as moving the
// farthest joint at `speed` takes, at least 2. The course's set_pos() is
// speed 0.625 rad/s (80 way-points a radian at 50 Hz).
void Interpolate(ArmMotion& arm, double t, const JointVector& q_measured, const JointVector& q,
                 double speed) {
  const double way_points_per_rad = 1.0 / (speed * kControlPeriodS);
  const int n =
      std::max(int(std::ceil(way_points_per_rad * (q - q_measured).cwiseAbs().maxCoeff())), 2);
  const double T = (n - 1) * kControlPeriodS;
  const JointVector v = (q - q_measured) / T;
  JointPath p = JointPath::StartingAt(t, q_measured, v);
  p.Append(q, v, T);
  arm.Follow(p);
}

bool Reached(const Observation& o, const JointVector& q, double tolerance) {
  return (o.own.q - q).norm() < tolerance;
}

std::optional<JointVector> Ik(const LynxModel& model, const Eigen::Isometry3d& X,
                              const JointVector& q_reference) {
  IkOptions ik;
  ik.q_reference = q_reference;
  const IkResult r = SolveIk(model, X, ik);
  if (!r.exact()) return std::nullopt;
  return r.solutions.front();
}

Eigen::Isometry3d Raised(Eigen::Isometry3d X, double dz) {
  X.translation().z() += dz;
  return X;
}

}  // namespace

SeedStaticPick::SeedStaticPick(std::string block, const Eigen::Isometry3d& X_BE_grasp,
                               const JointVector& q_grasp, const SeedSkillOptions& options)
    : block_(std::move(block)), X_BE_grasp_(X_BE_grasp), q_grasp_(q_grasp), options_(options) {}

SkillStatus SeedStaticPick::Step(SkillContext& ctx) {
  const double t = ctx.obs.t_s;
  const RememberedBlock* b = ctx.memory.Find(block_);
  if (b == nullptr) return Fail(SkillFailure::kBlockUnseen, "the block was never seen");
  const double in_phase = t - phase_start_s_;
  const auto next = [&](Phase p) {
    phase_ = p;
    phase_start_s_ = t;
  };
  switch (phase_) {
    case Phase::kStart: {
      ++ctx.stats.picks_attempted;
      block_z_before_ = b->X_BC.translation().z();
      const auto hover =
          Ik(ctx.arm.model(), Raised(X_BE_grasp_, options_.static_hover_m), q_grasp_);
      if (!hover)
        return Fail(SkillFailure::kOutOfReach, "the hover point above the block is out of reach");
      q_hover_ = *hover;
      ctx.arm.set_gripper_mm(options_.open_mm);
      Interpolate(ctx.arm, t, ctx.obs.own.q, q_hover_, options_.free_speed_rad_per_s);
      next(Phase::kHover);
      return SkillStatus::kRunning;
    }
    case Phase::kHover:
      if ((!ctx.arm.Done(t) || !Reached(ctx.obs, q_hover_, options_.reached_rad)) &&
          in_phase < options_.command_timeout_s) {
        return SkillStatus::kRunning;
      }
      Interpolate(ctx.arm, t, ctx.obs.own.q, q_grasp_, options_.careful_speed_rad_per_s);
      next(Phase::kDown);
      return SkillStatus::kRunning;
    case Phase::kDown:
      if (!ctx.arm.Done(t)) return SkillStatus::kRunning;
      ctx.arm.set_gripper_mm(options_.close_mm);
      next(Phase::kClose);
      return SkillStatus::kRunning;
    case Phase::kClose:
      if (in_phase < options_.close_wait_s) return SkillStatus::kRunning;
      Interpolate(ctx.arm, t, ctx.obs.own.q, q_hover_, options_.careful_speed_rad_per_s);
      next(Phase::kUp);
      return SkillStatus::kRunning;
    case Phase::kUp:
      if (!ctx.arm.Done(t)) return SkillStatus::kRunning;
      next(Phase::kCheck);
      return SkillStatus::kRunning;
    case Phase::kCheck:
      // The report checks the block's height after the lift.
      if (b->X_BC.translation().z() > block_z_before_ + options_.lifted_m &&
          b->latest.capture_time_s >= phase_start_s_) {
        ++ctx.stats.picks_succeeded;
        return SkillStatus::kSucceeded;
      }
      if (in_phase > 0.2) return Fail(SkillFailure::kNotHeld, "the block did not come up");
      return SkillStatus::kRunning;
  }
  return Fail(SkillFailure::kUnknownPhase, "unknown phase");
}

SeedDynamicPick::SeedDynamicPick(std::string block, std::function<double()> rate,
                                 const SeedSkillOptions& options)
    : block_(std::move(block)), rate_(std::move(rate)), options_(options) {}

bool SeedDynamicPick::PredictedGrasp(const SkillContext& ctx, Eigen::Isometry3d* X_BE,
                                     JointVector* q) const {
  const RememberedBlock* b = ctx.memory.Find(block_);
  if (b == nullptr || b->place != BlockPlace::kTurntable) return false;
  // 1.3.2: the block's pose turned about the table's centre by
  // omega * t_future (counted from the sample's capture).
  const double dtheta = rate_() * (ctx.obs.t_s + options_.t_future_s - b->latest.capture_time_s);
  const Eigen::Vector3d c_B = ctx.memory.X_BW() * Eigen::Vector3d::Zero();
  Eigen::Isometry3d X_BC = b->X_BC;
  X_BC.translation().z() += options_.platform_z_comp_m;
  const Eigen::Matrix3d R = RotZ(dtheta);
  X_BC.linear() = R * b->X_BC.linear();
  Eigen::Vector3d d = b->X_BC.translation() - c_B;
  d.head<2>() = R.topLeftCorner<2, 2>() * d.head<2>();
  X_BC.translation() = c_B + d;
  CubeGraspOptions go;
  go.include_side_grasps = false;
  go.q_reference = ctx.obs.own.q;
  const std::vector<CubeGrasp> grasps = FeasibleCubeGrasps(ctx.arm.model(), X_BC, go);
  if (grasps.empty()) return false;
  *X_BE = grasps.front().X_BE;
  *q = grasps.front().q;
  return true;
}

SkillStatus SeedDynamicPick::Step(SkillContext& ctx) {
  const double t = ctx.obs.t_s;
  const double in_phase = t - phase_start_s_;
  const auto next = [&](Phase p) {
    phase_ = p;
    phase_start_s_ = t;
  };
  Eigen::Isometry3d X_grasp;
  JointVector q_grasp;
  switch (phase_) {
    case Phase::kStart:
      ctx.arm.set_gripper_mm(options_.ready_gripper_mm);
      Interpolate(ctx.arm, t, ctx.obs.own.q, options_.q_ready, options_.free_speed_rad_per_s);
      next(Phase::kReady);
      return SkillStatus::kRunning;
    case Phase::kReady:
      if ((!ctx.arm.Done(t) || !Reached(ctx.obs, options_.q_ready, options_.reached_rad)) &&
          in_phase < options_.command_timeout_s) {
        return SkillStatus::kRunning;
      }
      ++ctx.stats.interceptions_attempted;
      next(Phase::kHover);
      [[fallthrough]];
    case Phase::kHover: {
      if (!PredictedGrasp(ctx, &X_grasp, &q_grasp))
        return Fail(SkillFailure::kOutOfReach, "no reachable top grasp of the block");
      const auto hover = Ik(ctx.arm.model(), Raised(X_grasp, options_.dynamic_hover_m), q_grasp);
      if (!hover)
        return Fail(SkillFailure::kOutOfReach, "the hover point above the block is out of reach");
      Command(ctx.arm, t, *hover);
      if (Reached(ctx.obs, *hover, options_.reached_rad))
        next(Phase::kDescend);
      else if (in_phase > options_.command_timeout_s)
        return Fail(SkillFailure::kNoMove, "never reached the hover point");
      return SkillStatus::kRunning;
    }
    case Phase::kDescend:
      if (!PredictedGrasp(ctx, &X_grasp, &q_grasp))
        return Fail(SkillFailure::kOutOfReach, "no reachable top grasp of the block");
      Command(ctx.arm, t, q_grasp);
      if (Reached(ctx.obs, q_grasp, options_.grasp_reached_rad)) {
        ctx.arm.set_gripper_mm(options_.close_mm);
        ++ctx.stats.interceptions_closed;
        next(Phase::kClose);
      } else if (in_phase > options_.command_timeout_s) {
        return Fail(SkillFailure::kNoMove, "never reached the grasp");
      }
      return SkillStatus::kRunning;
    case Phase::kClose:
      // Still on the predicted grasp while the fingers close.
      if (PredictedGrasp(ctx, &X_grasp, &q_grasp)) Command(ctx.arm, t, q_grasp);
      if (in_phase < options_.close_wait_s) return SkillStatus::kRunning;
      {
        const Eigen::Isometry3d X = EndEffectorPose(ctx.arm.model(), ctx.obs.own.q);
        const auto up = Ik(ctx.arm.model(), Raised(X, options_.dynamic_lift_m), ctx.obs.own.q);
        if (!up) return Fail(SkillFailure::kNoMove, "no raise from the grasp");
        q_raise_ = *up;
      }
      Command(ctx.arm, t, q_raise_);
      next(Phase::kRaise);
      return SkillStatus::kRunning;
    case Phase::kRaise:
      if (!Reached(ctx.obs, q_raise_, options_.reached_rad) && in_phase < 0.5) {
        return SkillStatus::kRunning;
      }
      next(Phase::kCheck);
      return SkillStatus::kRunning;
    case Phase::kCheck: {
      const RememberedBlock* b = ctx.memory.Find(block_);
      if (b != nullptr && b->latest.capture_time_s >= phase_start_s_ &&
          b->latest.X_WB.translation().z() >
              course::kTurntableTopZM + 0.5 * course::kBlockEdgeM + options_.lifted_m) {
        ++ctx.stats.interceptions_succeeded;
        return SkillStatus::kSucceeded;
      }
      if (in_phase > 0.2) return Fail(SkillFailure::kNotHeld, "the block did not come up");
      return SkillStatus::kRunning;
    }
  }
  return Fail(SkillFailure::kUnknownPhase, "unknown phase");
}

SeedStack::SeedStack(std::string block, const SeedSkillOptions& options)
    : block_(std::move(block)), options_(options) {}

SkillStatus SeedStack::Step(SkillContext& ctx) {
  const double t = ctx.obs.t_s;
  const double in_phase = t - phase_start_s_;
  const auto next = [&](Phase p) {
    phase_ = p;
    phase_start_s_ = t;
  };
  switch (phase_) {
    case Phase::kStart: {
      ++ctx.stats.places_attempted;
      // The stack's height from its highest block; its centre the goal's.
      const Eigen::Vector3d goal = GoalCenterB(ctx.memory.team());
      double top = goal.z();
      bool empty = true;
      for (const RememberedBlock& r : ctx.memory.blocks()) {
        if (r.place == BlockPlace::kOwnGoal && r.name != block_) {
          top = std::max(top, r.X_BC.translation().z() + 0.5 * course::kBlockEdgeM);
          empty = false;
        }
      }
      // The block's centre (assumed at the gripper's) at release, raised by
      // the arm's sag there.
      const Eigen::Vector3d p(goal.x(), goal.y(),
                              top + 0.5 * course::kBlockEdgeM + options_.stack_release_m +
                                  (empty ? options_.goal_down_z_comp_m : options_.stack_z_comp_m));
      Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
      X.translation() = p;
      X.linear() = empty ? Eigen::Matrix3d(TopGraspRotation(std::atan2(p.y(), p.x())))
                         : StackingGripRotation(p);
      const JointVector q_now = ctx.obs.own.q;
      const auto release = Ik(ctx.arm.model(), X, q_now);
      const auto above =
          Ik(ctx.arm.model(), Raised(X, options_.stack_above_m - options_.stack_release_m), q_now);
      // Arriving above the stack (the first block gripper down, at the edge
      // of the reach: lower).
      const auto travel =
          Ik(ctx.arm.model(), Raised(X, empty ? options_.first_travel_m : options_.stack_travel_m),
             q_now);
      if (!release || !above || !travel)
        return Fail(SkillFailure::kOutOfReach, "the stack is out of reach");
      q_release_ = *release;
      q_above_ = *above;
      q_travel_ = *travel;
      // Away from the stack, up: for the stacking grip back towards the
      // base too, so the next move does not sweep through it.
      Eigen::Isometry3d X_away = Raised(X, options_.stack_depart_m);
      if (!empty) X_away.translation() -= options_.stack_depart_m * X.linear().col(2);
      const auto away = Ik(ctx.arm.model(), X_away, *release);
      q_away_ = away ? *away : *travel;
      Interpolate(ctx.arm, t, ctx.obs.own.q, q_travel_, options_.carry_speed_rad_per_s);
      next(Phase::kTravel);
      return SkillStatus::kRunning;
    }
    case Phase::kTravel:
      if ((!ctx.arm.Done(t) || !Reached(ctx.obs, q_travel_, options_.reached_rad)) &&
          in_phase < options_.command_timeout_s) {
        return SkillStatus::kRunning;
      }
      Interpolate(ctx.arm, t, ctx.obs.own.q, q_above_, options_.careful_speed_rad_per_s);
      next(Phase::kAbove);
      return SkillStatus::kRunning;
    case Phase::kAbove:
      if (!ctx.arm.Done(t)) return SkillStatus::kRunning;
      Interpolate(ctx.arm, t, ctx.obs.own.q, q_release_, options_.careful_speed_rad_per_s);
      next(Phase::kDown);
      return SkillStatus::kRunning;
    case Phase::kDown:
      if (!ctx.arm.Done(t)) return SkillStatus::kRunning;
      ctx.arm.set_gripper_mm(options_.open_mm);
      next(Phase::kOpen);
      return SkillStatus::kRunning;
    case Phase::kOpen:
      if (in_phase < 0.3) return SkillStatus::kRunning;
      Interpolate(ctx.arm, t, ctx.obs.own.q, q_away_, options_.careful_speed_rad_per_s);
      next(Phase::kUp);
      return SkillStatus::kRunning;
    case Phase::kUp:
      if (!ctx.arm.Done(t)) return SkillStatus::kRunning;
      ++ctx.stats.places_succeeded;
      return SkillStatus::kSucceeded;
  }
  return Fail(SkillFailure::kUnknownPhase, "unknown phase");
}

}  // namespace lynxstack::control
