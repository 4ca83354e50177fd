// The optimal policy's flow (optimal_policy.h): what it decides first, and
// what it does when a skill ends. Each choice is in optimal_decisions.cc.

#include "lynxstack/control/policies/optimal_policy.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "lynxstack/control/policies/match_plan.h"
#include "lynxstack/control/skills/retreat_skill.h"

namespace lynxstack::control {
namespace {

constexpr int kMaxPlaceFailures = 3;

ocp::InterceptionOptions PlannerOptions(const OptimalPolicyOptions& options) {
  ocp::InterceptionOptions o;
  o.approach_gripper_mm = options.intercept_open_mm;
  return o;
}

// Among a fallen tower's blocks the fingers come down open only as far as
// on a turning block, 5 mm each side: fully open they reach 28 mm out and
// would need neighbours 44 mm away.
PickOptions GoalPickOptions(const OptimalPolicyOptions& options) {
  PickOptions po;
  po.squeeze_mm = options.squeeze_mm;
  po.open_mm = options.intercept_open_mm;
  return po;
}

// A carry planned round the other arm ends at the point above its target,
// as the closed form's does: straight down onto it within 2 mm (the
// default 5 mm corridor brought a held block's corner within 8 mm of a
// tower's top where the closed form keeps 10). The corridor holds the lift
// too: from a carry under way sideways (above 0.25 m/s or so) no plan
// keeps within it, so mid-carry re-plans mostly fail.
ocp::PointToPointOptions CarryPlannerOptions() {
  ocp::PointToPointOptions o;
  o.corridor_radius_m = 0.002;
  return o;
}

}  // namespace

OptimalPolicy::OptimalPolicy(Team team, const OptimalPolicyOptions& options)
    : SkillPolicy(team, ServoOptions{}, /*use_tracker=*/true, options.tracker, options.opponent),
      options_(options),
      planner_(std::make_unique<ocp::InterceptionPlanner>(model(), PlannerOptions(options))),
      tower_(model(), team, place_options_, options.tower),
      rebuild_(model(), options.rebuild_from_goal, GoalPickOptions(options)),
      race_(options.race) {
  if (!options.opponent.forecast) {
    throw std::invalid_argument(
        "OptimalPolicyOptions: opponent.forecast = false: the optimal policy plans round the "
        "other arm's forecast");
  }
  carry_planner_ = std::make_unique<ocp::PointToPointPlanner>(model(), CarryPlannerOptions());
}

OptimalPolicy::~OptimalPolicy() = default;

std::unique_ptr<Skill> OptimalPolicy::Decide(SkillContext& ctx) {
  Job job = DecideJob(ctx);
  task_ = job.task;
  p_B_park_ = job.p_B_park;
  return std::move(job.skill);
}

OptimalPolicy::Job OptimalPolicy::DecideJob(SkillContext& ctx) {
  yielding_ = false;
  tower_.Update(ctx.memory, holding_.has_value(), stats());
  if (retreat_) {
    retreat_ = false;
    return {std::make_unique<RetreatSkill>()};
  }
  if (holding_) return DecideHolding(ctx);
  // Whether the opponent plays shows in its first ticks: watch them first.
  if (ctx.obs.t_s < options_.opponent_watch_s && options_.blocks == BlockSet::kAll) return {};
  if (WatchingTheOtherArm(ctx)) return {};
  Job pick = DecidePick(ctx);
  int dynamics = 0;
  for (const RememberedBlock& b : ctx.memory.blocks()) {
    if (b.kind == BlockKind::kDynamic && b.place == BlockPlace::kTurntable &&
        !ctx.opponent.Holds(b)) {
      ++dynamics;
    }
  }
  if (pick && dynamics > 0 && options_.blocks == BlockSet::kAll) {
    return DecideStaticsOrTurntable(ctx, std::move(pick), dynamics);
  }
  if (pick) return pick;
  if (Job intercept = DecideIntercept(ctx)) {
    race_.ResetWait();
    return intercept;
  }
  // A turntable that stays contested with nothing on it to take (the
  // opponent's hand over the last blocks, or none with a plan) must not
  // leave the parked blocks off the tower to the end: after race_wait_s
  // they are stacked.
  if (race_.On(ctx) && !parked_.empty() && race_.Waited(ctx.obs.t_s, options_.race_wait_s)) {
    race_.ResetWait();
    return DecidePick(ctx, /*parked_in_race=*/true);
  }
  // Nothing to do, and the other arm forecast to come where the own arm
  // waits (a failed interception's hand left down at the blocks is struck
  // by a sweeper on every pass): out of its way, up and back.
  if (InTheOtherArmsWay(ctx)) return {std::make_unique<RetreatSkill>()};
  return {};
}

bool OptimalPolicy::PlaysForTheTable(const SkillContext& ctx) const {
  // An arm that takes its statics first plays the game and comes to the
  // table after (this policy, as the other arm): it is raced from then.
  return ctx.opponent.dynamic_taken() > 0 || std::isfinite(ctx.opponent.last_reached_down_s()) ||
         ctx.opponent.reached_own_statics();
}

bool OptimalPolicy::WatchingTheOtherArm(const SkillContext& ctx) const {
  // Before the first skill: an arm that has not yet come down to the
  // table's blocks may be racing for them (the seed policy's does within
  // about a second) or may never (an arm above them, or one that does not
  // move): the first choice, statics or the table, waits to see, while it
  // moves at most opponent_intent_watch_s, and until opponent_active_watch_s
  // for it to move at all.
  const double t = ctx.obs.t_s;
  return options_.blocks == BlockSet::kAll && !holding_ && ctx.stats.skills.empty() &&
         !PlaysForTheTable(ctx) &&
         t < (ctx.opponent.active() ? options_.opponent_intent_watch_s
                                    : options_.opponent_active_watch_s);
}

bool OptimalPolicy::InTheOtherArmsWay(const SkillContext& ctx) const {
  const ocp::ArmOccupancy* occupancy = ctx.opponent.occupancy();
  if (occupancy == nullptr) return false;
  const JointVector q = ctx.arm.ReferenceQ(ctx.obs.t_s);
  for (int k = 0; k < occupancy->step_count(); ++k) {
    const double t_k = occupancy->t0_s() + k * occupancy->dt_s();
    if (t_k < ctx.obs.t_s - 1e-9) continue;
    if (ocp::ArmClearanceM(model(), *occupancy, q, t_k, ctx.arm.gripper_mm()) <
        options_.idle_clearance_m) {
      return true;
    }
  }
  return false;
}

OptimalPolicy::Job OptimalPolicy::DecideHolding(SkillContext& ctx) {
  const RememberedBlock* held = ctx.memory.Find(holding_->name);
  // (Not again once taken from where it was parked: then it goes up.)
  if (held != nullptr && held->kind == BlockKind::kDynamic && race_.On(ctx) &&
      !parked_.count(held->name)) {
    if (Job park = DecidePark(ctx)) return park;
  }
  // A turntable block that would go on the tower with its white face down
  // or sideways is set down with the face turned (and taken again) when
  // the clock allows: the report's 3.1.2, Team 8's regrasps. A static's
  // too (a point, not three) if the clock also allows a regrasp for every
  // turntable block still to come. Not a static taken from the side
  // (beyond a top grasp's reach, a set-down there and a second pick are at
  // the edge of the reach).
  const bool regrasp_kind =
      held != nullptr &&
      (held->kind == BlockKind::kDynamic ||
       (options_.regrasp_statics && held->kind == BlockKind::kStatic && !held_from_side_ &&
        RegraspAffordable(ctx, options_.regrasp_s * double(TurntableBlocksLeft(ctx)))));
  if (regrasp_kind && !regrasped_.count(held->name) && RegraspAffordable(ctx)) {
    const std::optional<PlacementChoice> place =
        tower_.Place(holding_->X_EC, ctx.arm.ReferenceQ(ctx.obs.t_s));
    if (place && !place->white_up) {
      if (Job park = DecidePark(ctx, /*white_side_only=*/true)) {
        regrasped_.insert(held->name);
        ++stats().regrasps;
        return park;
      }
    }
  }
  return DecidePlace(ctx);
}

OptimalPolicy::Job OptimalPolicy::DecideStaticsOrTurntable(SkillContext& ctx, Job pick,
                                                           int dynamics) {
  MatchPlanInputs in;
  in.tower_blocks = int(tower_.view().blocks.size());
  in.statics_left = statics_reachable_;
  in.dynamics_left = dynamics;
  in.time_left_s = options_.match_duration_s - ctx.obs.t_s;
  in.static_cycle_s = options_.static_cycle_s;
  in.dynamic_cycle_s = options_.dynamic_cycle_s;
  // With the forecast, an arm that only moves above the blocks takes none:
  // it races only once it has come down to them (or taken one).
  const bool racer = PlaysForTheTable(ctx);
  in.opponent_take_rate_per_s = racer ? ctx.opponent.take_rate_per_s(ctx.obs.t_s) : 0.0;
  in.opponent_value_per_dynamic = racer ? options_.opponent_value_per_dynamic : 0.0;
  const bool statics_first = ChooseOrder(in).statics_first > 0;
  const bool window =
      racer && race_.On(ctx) &&
      ctx.opponent.table_visits().time_to_return_s(ctx.obs.t_s) >= options_.window_min_s;
  // A racer over the table expected to leave within leave_wait_s (or
  // that has stayed up to that much longer than its visits last) leaves
  // a window next, which a static cycle begun now would spend.
  const bool leaving =
      racer && race_.On(ctx) &&
      std::abs(ctx.opponent.table_visits().time_to_leave_s(ctx.obs.t_s)) <= options_.leave_wait_s;
  if (!statics_first || window || leaving) {
    if (Job intercept = DecideIntercept(ctx)) {
      race_.ResetWait();
      return intercept;
    }
    // The tracker still warming up (the first second): wait for it over
    // the table rather than start a static cycle.
    if (!ctx.tracker.has_estimate() && ctx.obs.t_s < options_.tracker_wait_s) {
      return MoveToReady(ctx);  // none once there: hold
    }
    // In a race, a block that cannot be taken this tick (the opponent's
    // hand there, no plan yet) may be takeable in a moment: wait a little
    // before spending a static cycle.
    if (race_.On(ctx) && !race_.Waited(ctx.obs.t_s, options_.race_wait_s)) return {};
    if (leaving) return {};
  }
  race_.ResetWait();
  return pick;
}

void OptimalPolicy::Finished(Skill& skill, SkillStatus status, SkillContext& ctx) {
  switch (task_) {
    case Task::kPick:
    case Task::kSidePick:
      PickEnded(skill, task_, status, ctx);
      return;
    case Task::kIntercept:
      InterceptEnded(skill, status, ctx);
      return;
    case Task::kNudge:
      if (status == SkillStatus::kFailed) {
        retries_.Failed(skill.target(), ctx.obs.t_s);
        retreat_ = skill.failure() == SkillFailure::kBackedOff;
      }
      ctx.arm.set_gripper_mm(30.0);
      return;
    case Task::kPlace:
    case Task::kPark:
      PlaceEnded(skill, task_, status, ctx);
      return;
    case Task::kOther:
      return;
  }
}

void OptimalPolicy::PickEnded(const Skill& skill, Task task, SkillStatus status,
                              SkillContext& ctx) {
  const bool from_goal = rebuild_.IsTarget(skill.target());
  stats().goal_picks += from_goal ? 1 : 0;
  if (status == SkillStatus::kSucceeded) {
    holding_ = *skill.taken();
    held_from_side_ = task == Task::kSidePick;
    return;
  }
  if (from_goal) rebuild_.Failed(skill.target());
  retries_.Failed(skill.target(), ctx.obs.t_s);
  ctx.arm.set_gripper_mm(30.0);
}

void OptimalPolicy::InterceptEnded(const Skill& skill, SkillStatus status, SkillContext& ctx) {
  if (status == SkillStatus::kSucceeded) {
    holding_ = *skill.taken();
    held_from_side_ = false;
    return;
  }
  const double t = ctx.obs.t_s;
  // A race refused, or the other arm in the way (its forecast leaving no
  // clear plan now), is no failure of the block: soon again. A block whose
  // plans keep failing is tried ever less often, 3, 6, then 12 s after (a
  // block an opponent knocks about can fail most of its plans, each a
  // cold solve).
  const bool plan_failed = skill.failure() == SkillFailure::kNoPlan;
  int& in_a_row = plan_failures_in_a_row_[skill.target()];
  in_a_row = plan_failed ? in_a_row + 1 : 0;
  const double wait_s = kRetryAfterS * double(1 << std::min(2, std::max(0, in_a_row - 1)));
  const bool soon_again = skill.failure() == SkillFailure::kRaceRefused ||
                          skill.failure() == SkillFailure::kOtherArmInTheWay;
  retries_.Failed(skill.target(), soon_again ? t - kRetryAfterS + options_.race_retry_s
                                             : t + wait_s - kRetryAfterS);
  ctx.arm.set_gripper_mm(30.0);
  retreat_ = skill.failure() == SkillFailure::kBackedOff;
}

void OptimalPolicy::PlaceEnded(const Skill& skill, Task task, SkillStatus status,
                               SkillContext& ctx) {
  if (status == SkillStatus::kSucceeded && task == Task::kPark) {
    parked_.insert(skill.target());
    holding_.reset();
    ctx.arm.set_gripper_mm(30.0);
    return;
  }
  // A set-down that failed (at the edge of the reach, the grip measured
  // in the carry can put the descent or the retreat out of it) is not
  // tried at the same spot again.
  if (status == SkillStatus::kFailed && task == Task::kPark) failed_parking_B_.push_back(p_B_park_);
  // A block let go that came to rest on an own platform, though not where
  // it was put, is parked all the same: else a turntable block there is
  // nobody's (neither an own static nor parked) and is never taken again
  // (a set-down 7.9 mm off left one there for the last 35 s of a match).
  const RememberedBlock* b = ctx.memory.Find(skill.target());
  if (status == SkillStatus::kFailed && task == Task::kPark && skill.released() && b != nullptr &&
      (b->place == BlockPlace::kOwnStaticA || b->place == BlockPlace::kOwnStaticB)) {
    parked_.insert(skill.target());
  }
  // A place that failed before letting go keeps the block for another
  // try, a few times; the block is let go only where it was (a drop).
  if (status == SkillStatus::kFailed && !skill.released() && b != nullptr &&
      b->place == BlockPlace::kHeld && ++place_failures_ < kMaxPlaceFailures) {
    return;
  }
  if (status == SkillStatus::kFailed && !skill.released()) {
    ++stats().drops;
    // A block that could not be placed twice over is left alone.
    if (++drops_of_[skill.target()] >= 2) retries_.Failed(skill.target(), 1e9);
  }
  place_failures_ = 0;
  holding_.reset();
  ctx.arm.set_gripper_mm(30.0);
}

}  // namespace lynxstack::control
