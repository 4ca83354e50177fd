#include "lynxstack/control/policies/optimal_policy.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "lynxstack/control/belief/tower.h"
#include "lynxstack/control/belief/turntable_prediction.h"
#include "lynxstack/control/motion/grasp_geometry.h"
#include "lynxstack/control/policies/match_plan.h"
#include "lynxstack/control/policies/parking.h"
#include "lynxstack/control/skills/intercept_skill.h"
#include "lynxstack/control/skills/move_skill.h"
#include "lynxstack/control/skills/pick_skill.h"
#include "lynxstack/control/skills/place_skill.h"
#include "lynxstack/control/skills/placement.h"
#include "lynxstack/control/skills/retreat_skill.h"
#include "lynxstack/core/cube_grasps.h"
#include "lynxstack/core/geometry.h"
#include "lynxstack/core/inverse_kinematics.h"
#include "lynxstack/ocp/finger_clearance.h"

namespace lynxstack::control {
namespace {

constexpr double kRetryAfterS = 3.0;
constexpr int kMaxPlaceFailures = 3;

// The columns every move keeps above: the blocks on the platforms and the
// turntable and the tower (all but `except`).
std::vector<Column> Obstacles(const BlockMemory& memory, const std::string& except) {
  std::vector<Column> columns;
  for (const RememberedBlock& b : memory.blocks()) {
    if (b.name == except || b.place == BlockPlace::kHeld || b.place == BlockPlace::kGone) continue;
    columns.push_back(BlockColumn(b.X_BC.translation(), 0.01));
  }
  return columns;
}

// Whether a top pick's straight lift from the grasp X_BE (configuration
// q_grasp) ends within reach: at the edge of the reach a grasp can be, its
// lift not (the goal's far half gripper down; tuning seed 11 tried such a
// static 6 times).
bool LiftEndReachable(const LynxModel& model, const Eigen::Isometry3d& X_BE,
                      const JointVector& q_grasp, double lift_height_m) {
  Eigen::Isometry3d X_lift = X_BE;
  X_lift.translation().z() += lift_height_m;
  IkOptions ik;
  ik.q_reference = q_grasp;
  return SolveIk(model, X_lift, ik).exact();
}

// Whether no block lies on the resting block b or leans on it: no centre
// within an edge and a half horizontally and more than half an edge higher.
bool NothingOn(const BlockMemory& memory, const RememberedBlock& b) {
  for (const RememberedBlock& o : memory.blocks()) {
    if (o.name == b.name || o.place == BlockPlace::kHeld || o.place == BlockPlace::kGone) continue;
    if ((o.p_B_mean - b.p_B_mean).head<2>().norm() < 1.5 * course::kBlockEdgeM &&
        o.p_B_mean.z() > b.p_B_mean.z() + 0.5 * course::kBlockEdgeM) {
      return false;
    }
  }
  return true;
}

// Whether a top grasp of the resting block b, at configuration q_grasp,
// can come down without touching another block (NothingOn is the
// caller's): at the pick's hover point the gripper, open, above every
// other block's column (the columns the move there keeps above,
// Obstacles); and on the way down and at the grasp the open fingers clear
// of every neighbour whose top is above their tips, by the interception
// planner's test and margin (ocp/finger_clearance.h), and no point of the
// gripper at the grasp inside the column, widened by that margin, of a
// neighbour whose top is above b's (a stack beside it); and the lift's end
// within reach.
bool TopGraspClear(const LynxModel& model, const BlockMemory& memory, const RememberedBlock& b,
                   const Eigen::Isometry3d& X_BE, const JointVector& q_grasp,
                   const PickOptions& pick) {
  constexpr double kTipBelowCentreM = 0.005;
  const double half_edge = 0.5 * course::kBlockEdgeM;
  const Eigen::Vector3d& c = b.p_B_mean;
  const double psi = std::atan2(X_BE.linear()(1, 0), X_BE.linear()(0, 0));
  const double half_opening = model.gripper.HalfOpeningM(pick.open_mm);
  std::vector<Column> taller;  // neighbours whose tops are above b's
  for (const RememberedBlock& o : memory.blocks()) {
    if (o.name == b.name || o.place == BlockPlace::kHeld || o.place == BlockPlace::kGone) continue;
    const Eigen::Vector3d& p = o.p_B_mean;
    if (p.z() > c.z() + 0.002) taller.push_back(BlockColumn(p, ocp::kFingerClearanceMarginM));
    if (c.z() - kTipBelowCentreM > p.z() + half_edge + 0.002) continue;
    if (ocp::OpenFingerClearance(model.gripper, half_opening, X_BE.translation().head<2>(), psi,
                                 p.head<2>()) < ocp::kFingerClearanceMarginM) {
      return false;
    }
  }
  const auto above = [&](const JointVector& q, const std::vector<Column>& columns, double margin) {
    for (const Eigen::Vector3d& p : GripperPoints(model, q)) {
      for (const Column& col : columns) {
        if ((p.head<2>() - col.center_B).norm() < col.radius_m && p.z() < col.top_z_m + margin) {
          return false;
        }
      }
    }
    return true;
  };
  if (!above(q_grasp, taller, 0.0)) return false;
  Eigen::Isometry3d X_hover = X_BE;
  X_hover.translation().z() += pick.hover_height_m;
  IkOptions ik;
  ik.q_reference = q_grasp;
  const IkResult hover = SolveIk(model, X_hover, ik);
  if (!hover.exact() ||
      !above(hover.solutions.front(), Obstacles(memory, b.name), pick.clearance_margin_m)) {
    return false;
  }
  return LiftEndReachable(model, X_BE, q_grasp, pick.lift_height_m);
}

}  // namespace

OptimalPolicy::OptimalPolicy(Team team, const OptimalPolicyOptions& options)
    : SkillPolicy(team, ServoOptions{}, /*use_tracker=*/true, options.tracker),
      options_(options),
      planner_(std::make_unique<ocp::InterceptionPlanner>(model(), [&] {
        ocp::InterceptionOptions o;
        o.approach_gripper_mm = options.intercept_open_mm;
        return o;
      }())) {}

OptimalPolicy::~OptimalPolicy() = default;

void OptimalPolicy::UpdateTower(const SkillContext& ctx) {
  const std::vector<Eigen::Vector2d> sites = TowerSitesB(team());
  // Only a block still to be placed can topple the tower.
  bool block_left = holding_.has_value();
  for (const RememberedBlock& b : ctx.memory.blocks()) {
    block_left |= b.place == BlockPlace::kTurntable ||
                  ((b.place == BlockPlace::kOwnStaticA || b.place == BlockPlace::kOwnStaticB) &&
                   (b.kind == BlockKind::kDynamic || b.owner == team()));
  }
  for (;;) {
    tower_ = ViewTower(ctx.memory, sites[tower_site_], 0.5, 0.003, TowerSiteRadiusM(tower_site_));
    // Would the stack, with the next block where it would go (turned as
    // the top one: only the top interface sees its footprint), still
    // stand? Else the next tower.
    std::vector<Eigen::Isometry3d> with_next = tower_.X_BC;
    Eigen::Isometry3d X_next = with_next.empty() ? Eigen::Isometry3d::Identity() : with_next.back();
    X_next.translation() = tower_.next_B;
    with_next.push_back(X_next);
    if (!block_left || tower_site_ + 1 >= sites.size() || !options_.new_tower_when_unstable ||
        StackMarginM(with_next) >= options_.min_stack_margin_m) {
      break;
    }
    ++tower_site_;
    ++stats().towers_started;
  }
  // The goal's other blocks (the tower before) are the descent's
  // keep-outs; the descent starts above them, so that the move to its start
  // has nothing of them in the way.
  tower_keep_clear_.clear();
  tower_keep_clear_names_.clear();
  tower_place_options_ = place_options_;
  double top_z = -std::numeric_limits<double>::infinity();
  for (const RememberedBlock& b : ctx.memory.blocks()) {
    if (b.place != BlockPlace::kOwnGoal ||
        std::find(tower_.blocks.begin(), tower_.blocks.end(), b.name) != tower_.blocks.end()) {
      continue;
    }
    tower_keep_clear_.push_back(BlockColumn(b.p_B_mean, place_options_.clearance_margin_m));
    tower_keep_clear_names_.push_back(b.name);
    top_z = std::max(top_z, tower_keep_clear_.back().top_z_m);
  }
  // The held block's bottom (half an edge below its centre) a margin and
  // a centimetre above the tops; the descent as fast as the usual one.
  const double approach = top_z + place_options_.clearance_margin_m + 0.01 +
                          0.5 * course::kBlockEdgeM - tower_.next_B.z();
  if (approach > place_options_.approach_height_m) {
    tower_place_options_.approach_height_m = approach;
    tower_place_options_.descend_duration_s *= approach / place_options_.approach_height_m;
  }
}

std::optional<PlacementChoice> OptimalPolicy::PlaceOnTower(const Eigen::Isometry3d& X_EC,
                                                           const JointVector& q_reference,
                                                           const std::string& except) const {
  std::vector<Column> keep_clear;
  for (std::size_t k = 0; k < tower_keep_clear_.size(); ++k) {
    if (tower_keep_clear_names_[k] != except) keep_clear.push_back(tower_keep_clear_[k]);
  }
  // The block square on the one below (placement.h, kAlignedSquareYawRad);
  // the first one square to the radial line from the base, where the
  // stacking grip (the only one that reaches above the third layer) holds
  // the blocks above it.
  const double square_yaw_rad = tower_.X_BC.empty()
                                    ? SquareYawRad(StackingGripRotation(tower_.next_B))
                                    : SquareYawRad(tower_.X_BC.back().linear());
  return ChoosePlacement(model(), X_EC, tower_.next_B, tower_place_options_.release_gap_m,
                         tower_place_options_.approach_height_m, q_reference, GoalCenterB(team()),
                         keep_clear, square_yaw_rad);
}

std::unique_ptr<Skill> OptimalPolicy::Decide(SkillContext& ctx) {
  yielding_ = false;
  UpdateTower(ctx);
  if (retreat_) {
    retreat_ = false;
    return std::make_unique<RetreatSkill>();
  }
  if (holding_) {
    const RememberedBlock* held = ctx.memory.Find(holding_->name);
    // (Not again once taken from where it was parked: then it goes up.)
    if (held != nullptr && held->kind == BlockKind::kDynamic && RaceOn(ctx) &&
        !parked_.count(held->name)) {
      if (std::unique_ptr<Skill> park = DecidePark(ctx)) return park;
    }
    // A turntable block that would go on the tower with its white face down
    // or sideways is set down with the face turned (and taken again) when
    // the clock allows: the report's 3.1.2, Team 8's regrasps. A static's
    // too (a point, not three) if the clock also allows a regrasp for every
    // turntable block still to come: alone the last block is placed at
    // about 35 s, and on tuning seeds 1001-1020 statics ended white face up
    // 29 times in 80 (turntable blocks 83 in 100). Not a static taken from
    // the side (beyond a top grasp's reach, a set-down there and a second
    // pick are at the edge of the reach: tuning seed 1029 dropped one).
    const bool regrasp_kind =
        held != nullptr &&
        (held->kind == BlockKind::kDynamic ||
         (options_.regrasp_statics && held->kind == BlockKind::kStatic && !held_from_side_ &&
          RegraspAffordable(ctx, options_.regrasp_s * double(TurntableBlocksLeft(ctx)))));
    if (regrasp_kind && !regrasped_.count(held->name) && RegraspAffordable(ctx)) {
      const std::optional<PlacementChoice> place =
          PlaceOnTower(holding_->X_EC, ctx.arm.ReferenceQ(ctx.obs.t_s));
      if (place && !place->white_up) {
        if (std::unique_ptr<Skill> park = DecidePark(ctx, /*white_side_only=*/true)) {
          regrasped_.insert(held->name);
          ++stats().regrasps;
          return park;
        }
      }
    }
    return DecidePlace(ctx);
  }
  // Whether the opponent plays shows in its first ticks: watch them first.
  if (ctx.obs.t_s < options_.opponent_watch_s && options_.blocks == BlockSet::kAll) return nullptr;
  // Statics first or dynamics first, by the points expected at the end.
  std::unique_ptr<Skill> pick = DecidePick(ctx);
  int dynamics = 0;
  for (const RememberedBlock& b : ctx.memory.blocks()) {
    if (b.kind == BlockKind::kDynamic && b.place == BlockPlace::kTurntable &&
        !ctx.opponent.Holds(b)) {
      ++dynamics;
    }
  }
  if (pick && dynamics > 0 && options_.blocks == BlockSet::kAll) {
    MatchPlanInputs in;
    in.tower_blocks = int(tower_.blocks.size());
    in.statics_left = statics_reachable_;
    in.dynamics_left = dynamics;
    in.time_left_s = options_.match_duration_s - ctx.obs.t_s;
    in.static_cycle_s = options_.static_cycle_s;
    in.dynamic_cycle_s = options_.dynamic_cycle_s;
    in.opponent_take_rate_per_s = ctx.opponent.take_rate_per_s(ctx.obs.t_s);
    in.opponent_value_per_dynamic =
        ctx.opponent.active() ? options_.opponent_value_per_dynamic : 0.0;
    if (ChooseOrder(in).statics_first == 0) {
      if (std::unique_ptr<Skill> intercept = DecideIntercept(ctx)) {
        race_wait_since_s_ = -1.0;
        return intercept;
      }
      // The tracker still warming up (the first second): wait for it over
      // the table rather than start a static cycle.
      if (!ctx.tracker.has_estimate() && ctx.obs.t_s < options_.tracker_wait_s) {
        return MoveToReady(ctx);  // nullptr once there: hold
      }
      // In a race, a block that cannot be taken this tick (the opponent's
      // hand there, no plan yet) may be takeable in a moment: wait a little
      // before spending a static cycle.
      if (RaceOn(ctx)) {
        if (race_wait_since_s_ < 0.0) race_wait_since_s_ = ctx.obs.t_s;
        if (ctx.obs.t_s - race_wait_since_s_ < options_.race_wait_s) return nullptr;
      }
    }
    race_wait_since_s_ = -1.0;
    return pick;
  }
  if (pick) return pick;
  if (std::unique_ptr<Skill> intercept = DecideIntercept(ctx)) {
    race_wait_since_s_ = -1.0;
    return intercept;
  }
  // A turntable that stays contested with nothing on it to take (the
  // opponent's hand over the last blocks, or none with a plan) must not
  // leave the parked blocks off the tower to the end: after race_wait_s
  // they are stacked.
  if (RaceOn(ctx) && !parked_.empty()) {
    if (race_wait_since_s_ < 0.0) race_wait_since_s_ = ctx.obs.t_s;
    if (ctx.obs.t_s - race_wait_since_s_ >= options_.race_wait_s) {
      race_wait_since_s_ = -1.0;
      return DecidePick(ctx, /*parked_in_race=*/true);
    }
  }
  return nullptr;
}

std::unique_ptr<Skill> OptimalPolicy::MoveToReady(SkillContext& ctx) {
  if (at_ready_) return nullptr;  // there: hold
  at_ready_ = true;
  // Gripper down just outside the table on the own side, above its blocks
  // (out of the way of an opponent going for the centre).
  const Eigen::Vector3d c = ctx.memory.X_BW() * Eigen::Vector3d::Zero();
  const Eigen::Vector3d p = c - 0.11 * Eigen::Vector3d(c.x(), c.y(), 0).normalized() +
                            Eigen::Vector3d(0, 0, options_.ready_height_m);
  IkOptions ik;
  ik.q_reference = ctx.arm.ReferenceQ(ctx.obs.t_s);
  const IkResult r = SolveIk(model(), MakePose(TopGraspRotation(std::atan2(p.y(), p.x())), p), ik);
  if (!r.exact()) return nullptr;
  return std::make_unique<MoveSkill>(r.solutions.front(), Obstacles(ctx.memory, ""));
}

bool OptimalPolicy::NextTowerSite(const SkillContext& ctx) {
  if (tower_site_ + 1 >= TowerSitesB(team()).size()) return false;
  ++tower_site_;
  ++stats().towers_started;
  UpdateTower(ctx);
  return true;
}

std::unique_ptr<Skill> OptimalPolicy::DecidePick(SkillContext& ctx, bool parked_in_race) {
  // Blocks that could be taken but not put on the tower (fallen blocks
  // beside it in the way of every descent) go on the next one.
  for (;;) {
    bool no_placement = false;
    std::unique_ptr<Skill> pick = DecidePickForTower(ctx, parked_in_race, &no_placement);
    if (pick || !no_placement || !NextTowerSite(ctx)) return pick;
  }
}

std::unique_ptr<Skill> OptimalPolicy::DecidePickForTower(SkillContext& ctx, bool parked_in_race,
                                                         bool* no_placement) {
  const double t = ctx.obs.t_s;
  const JointVector q_ref = ctx.arm.ReferenceQ(t);
  struct Best {
    const RememberedBlock* block = nullptr;
    CubeGrasp grasp;
    double cost = std::numeric_limits<double>::infinity();
    bool side = false;
  } best;
  statics_reachable_ = 0;
  const bool race = RaceOn(ctx) && !parked_in_race;
  const std::set<std::string> standing = StandingGoalBlocks(ctx);
  for (const RememberedBlock& b : ctx.memory.blocks()) {
    if (b.place == BlockPlace::kOwnGoal) {
      const std::optional<GoalPick> g = BestGoalPick(ctx, b, standing);
      if (g && g->cost < best.cost) best = {&b, g->grasp, g->cost, g->side};
      continue;
    }
    // Own statics, and turntable blocks parked on the own platforms once
    // the turntable is no longer contested (above the statics).
    const bool parked = parked_.count(b.name) > 0;
    if (parked ? race : (b.kind != BlockKind::kStatic || b.owner != team())) continue;
    if (!parked && options_.blocks == BlockSet::kDynamicOnly) continue;
    if (b.place != BlockPlace::kOwnStaticA && b.place != BlockPlace::kOwnStaticB) continue;
    const auto failed = failed_at_s_.find(b.name);
    if (failed != failed_at_s_.end() && t - failed->second < kRetryAfterS) continue;
    CubeGraspOptions go;
    go.include_side_grasps = false;
    go.q_reference = q_ref;
    Eigen::Isometry3d X_BC = b.X_BC;
    X_BC.translation() = b.p_B_mean;
    // Top grasps whose lift ends within reach (at the edge of the reach a
    // grasp can be, its lift not: tuning seed 11 tried one 6 times).
    std::vector<CubeGrasp> grasps = FeasibleCubeGrasps(model(), X_BC, go);
    grasps.erase(std::remove_if(grasps.begin(), grasps.end(),
                                [&](const CubeGrasp& g) {
                                  return !LiftEndReachable(model(), g.X_BE, g.q,
                                                           PickOptions{}.lift_height_m);
                                }),
                 grasps.end());
    // Statics first (a static set down for its face is one of them).
    const double later = parked && b.kind == BlockKind::kDynamic ? 50.0 : 0.0;
    if (grasps.empty()) {
      // Beyond a top grasp: from the side, if that and its way-points reach.
      SidePickSkill side(b.name, b.p_B_mean, {});
      IkOptions ik;
      ik.q_reference = q_ref;
      const IkResult at = SolveIk(model(), side.grasp(), ik);
      if (!at.exact()) continue;
      ++statics_reachable_;
      const Eigen::Isometry3d X_EC(side.grasp().inverse() * X_BC);
      const std::optional<PlacementChoice> place = PlaceOnTower(X_EC, at.solutions.front());
      *no_placement |= !place;
      if (!place) continue;
      // After every top grasp: it takes longer.
      const double cost =
          later + 20.0 + (place->white_up ? 0.0 : 10.0) + (at.solutions.front() - q_ref).norm();
      if (cost < best.cost) {
        CubeGrasp g;
        g.kind = GraspKind::kSide;
        g.X_BE = side.grasp();
        g.q = at.solutions.front();
        best = {&b, g, cost, true};
      }
      continue;
    }
    if (!parked || b.kind == BlockKind::kStatic) ++statics_reachable_;
    bool placeable = false;
    for (const CubeGrasp& g : grasps) {
      const Eigen::Isometry3d X_EC(g.X_BE.inverse() * X_BC);
      const std::optional<PlacementChoice> place = PlaceOnTower(X_EC, g.q);
      placeable |= place.has_value();
      if (!place) continue;
      const double cost = later + (place->white_up ? 0.0 : 10.0) + (g.q - q_ref).norm();
      if (cost < best.cost) best = {&b, g, cost, false};
    }
    *no_placement |= !placeable;
  }
  if (best.block == nullptr) return nullptr;
  PickOptions po;
  po.squeeze_mm = options_.squeeze_mm;
  holding_.reset();
  // (Counted when it ends: Decide may run an interception instead.)
  goal_pick_target_ = best.block->place == BlockPlace::kOwnGoal ? best.block->name : "";
  if (!goal_pick_target_.empty() && !best.side) po = GoalPickOptions();
  if (best.side) {
    SidePickOptions so;
    so.pick = po;
    return std::make_unique<SidePickSkill>(best.block->name, best.block->p_B_mean,
                                           Obstacles(ctx.memory, best.block->name), so);
  }
  return std::make_unique<TopPickSkill>(best.block->name, best.grasp.X_BE, best.grasp.q,
                                        Obstacles(ctx.memory, best.block->name), po);
}

PickOptions OptimalPolicy::GoalPickOptions() const {
  // Among a fallen tower's blocks the fingers come down open only as far as
  // on a turning block, 5 mm each side: fully open they reach 28 mm out and
  // would need neighbours 44 mm away.
  PickOptions po;
  po.squeeze_mm = options_.squeeze_mm;
  po.open_mm = options_.intercept_open_mm;
  return po;
}

std::set<std::string> OptimalPolicy::StandingGoalBlocks(const SkillContext& ctx) const {
  // The tower being built, and every other site's stack of two and more:
  // a single block at another site is a fallen tower's bottom, better on
  // top of this one.
  std::set<std::string> standing(tower_.blocks.begin(), tower_.blocks.end());
  const std::vector<Eigen::Vector2d> sites = TowerSitesB(team());
  for (std::size_t s = 0; s < sites.size(); ++s) {
    if (s == tower_site_) continue;
    const TowerView v = ViewTower(ctx.memory, sites[s], 0.5, 0.003, TowerSiteRadiusM(s));
    if (v.blocks.size() >= 2) standing.insert(v.blocks.begin(), v.blocks.end());
  }
  return standing;
}

std::optional<OptimalPolicy::GoalPick> OptimalPolicy::BestGoalPick(
    const SkillContext& ctx, const RememberedBlock& b,
    const std::set<std::string>& standing) const {
  if (!options_.rebuild_from_goal || standing.count(b.name)) return std::nullopt;
  // (Tried twice in vain, it is left: seed 1012, a block beside a tower of
  // nine, its hover reachable only through the tower's column.)
  const auto tries = goal_pick_failures_.find(b.name);
  if (tries != goal_pick_failures_.end() && tries->second >= 2) return std::nullopt;
  const auto failed = failed_at_s_.find(b.name);
  if (failed != failed_at_s_.end() && ctx.obs.t_s - failed->second < kRetryAfterS) {
    return std::nullopt;
  }
  if (!NothingOn(ctx.memory, b)) return std::nullopt;
  const JointVector q_ref = ctx.arm.ReferenceQ(ctx.obs.t_s);
  CubeGraspOptions go;
  go.include_side_grasps = false;
  go.q_reference = q_ref;
  Eigen::Isometry3d X_BC = b.X_BC;
  X_BC.translation() = b.p_B_mean;
  // After every block still to be taken off the platforms (a block in the
  // goal scores already; on the tower it scores more), side grasps after
  // top grasps.
  std::optional<GoalPick> best;
  for (const CubeGrasp& g : FeasibleCubeGrasps(model(), X_BC, go)) {
    if (!TopGraspClear(model(), ctx.memory, b, g.X_BE, g.q, GoalPickOptions())) continue;
    const std::optional<PlacementChoice> place =
        PlaceOnTower(g.X_BE.inverse() * X_BC, g.q, /*except=*/b.name);
    if (!place) continue;
    const double cost = 100.0 + (place->white_up ? 0.0 : 10.0) + (g.q - q_ref).norm();
    if (!best || cost < best->cost) best = GoalPick{g, false, cost};
  }
  if (best) return best;
  // The goal's far half is beyond a top grasp's reach: from the side
  // (SidePickSkill), if nothing is in its sweep, nothing stands within 35
  // mm of the block (the fingers come in fully open beside it) and the
  // block is near square to the approach (the squeeze squares it).
  for (const RememberedBlock& o : ctx.memory.blocks()) {
    if (o.name == b.name || o.place == BlockPlace::kHeld || o.place == BlockPlace::kGone) continue;
    if (InSidePickSweep(model(), b.p_B_mean, o.p_B_mean)) return std::nullopt;
    if ((o.p_B_mean - b.p_B_mean).head<2>().norm() < 0.035 &&
        o.p_B_mean.z() > b.p_B_mean.z() - 0.5 * course::kBlockEdgeM) {
      return std::nullopt;
    }
  }
  // (The tilt: the most vertical of its axes against e_z.)
  if (X_BC.linear().row(2).cwiseAbs().maxCoeff() < std::cos(10.0 * M_PI / 180.0)) {
    return std::nullopt;
  }
  SidePickSkill side(b.name, b.p_B_mean, {});
  IkOptions ik;
  ik.q_reference = q_ref;
  const IkResult at = SolveIk(model(), side.grasp(), ik);
  if (!at.exact()) return std::nullopt;
  const std::optional<PlacementChoice> place =
      PlaceOnTower(side.grasp().inverse() * X_BC, at.solutions.front(), /*except=*/b.name);
  if (!place) return std::nullopt;
  CubeGrasp g;
  g.kind = GraspKind::kSide;
  g.X_BE = side.grasp();
  g.q = at.solutions.front();
  return GoalPick{g, true,
                  120.0 + (place->white_up ? 0.0 : 10.0) + (at.solutions.front() - q_ref).norm()};
}

int OptimalPolicy::TurntableBlocksLeft(const SkillContext& ctx) const {
  int n = 0;
  for (const RememberedBlock& b : ctx.memory.blocks()) n += b.place == BlockPlace::kTurntable;
  return n;
}

bool OptimalPolicy::RegraspAffordable(const SkillContext& ctx, double reserve_s) const {
  if (!options_.regrasp_for_white || RaceOn(ctx)) return false;
  // The work left (each block not yet on the tower, this one included) and
  // a regrasp, within the time left less a margin.
  double work = options_.regrasp_s + reserve_s;
  for (const RememberedBlock& b : ctx.memory.blocks()) {
    if (b.place == BlockPlace::kTurntable) work += options_.dynamic_cycle_s;
    const bool mine = (b.kind == BlockKind::kStatic && b.owner == team()) || parked_.count(b.name);
    if (mine && (b.place == BlockPlace::kOwnStaticA || b.place == BlockPlace::kOwnStaticB)) {
      work += options_.static_cycle_s;
    }
    if (b.place == BlockPlace::kHeld) work += options_.static_cycle_s;
  }
  return work < options_.match_duration_s - ctx.obs.t_s - options_.regrasp_margin_s;
}

bool OptimalPolicy::RaceOn(const SkillContext& ctx) const {
  if (!options_.park_when_contested || !ctx.opponent.active()) return false;
  for (const RememberedBlock& b : ctx.memory.blocks()) {
    if (b.kind == BlockKind::kDynamic && b.place == BlockPlace::kTurntable) return true;
  }
  return false;
}

std::unique_ptr<Skill> OptimalPolicy::DecidePark(SkillContext& ctx, bool white_side_only) {
  // A regrasp's set-down is a choice, not a race's: 15 mm inside the plate's
  // edges, not 5 (tuning seed 1029: a static set down 4 mm inside, pushed
  // off by the fingers coming down to take it again).
  const std::optional<ParkingChoice> spot = ChooseParking(
      model(), holding_->X_EC, ctx.memory, holding_->name, ctx.arm.ReferenceQ(ctx.obs.t_s),
      place_options_, failed_parking_B_, white_side_only ? 0.015 : 0.005);
  if (!spot || (white_side_only && !spot->white_side)) return nullptr;
  PlaceOptions po = place_options_;
  po.expected_place =
      spot->platform == PlatformKind::kStaticA ? BlockPlace::kOwnStaticA : BlockPlace::kOwnStaticB;
  return std::make_unique<PlaceSkill>(*holding_, spot->p_B, spot->R_BE, spot->stacking_grip,
                                      Obstacles(ctx.memory, holding_->name), po);
}

std::unique_ptr<Skill> OptimalPolicy::DecidePlace(SkillContext& ctx) {
  const double t = ctx.obs.t_s;
  std::optional<PlacementChoice> place = PlaceOnTower(holding_->X_EC, ctx.arm.ReferenceQ(t));
  while (!place && NextTowerSite(ctx)) place = PlaceOnTower(holding_->X_EC, ctx.arm.ReferenceQ(t));
  if (!place) {
    holding_.reset();  // nowhere to put it: let go where it is (counted as a drop)
    ++stats().drops;
    ctx.arm.set_gripper_mm(30.0);
    return nullptr;
  }
  return std::make_unique<PlaceSkill>(*holding_, tower_.next_B, place->R_BE, place->stacking_grip,
                                      Obstacles(ctx.memory, holding_->name), tower_place_options_);
}

unsigned OptimalPolicy::WhiteFaceMask(const SkillContext& ctx, const std::string& block) const {
  const RememberedBlock* b = ctx.memory.Find(block);
  const estimators::TurntableEstimate& e = ctx.tracker.estimate();
  const estimators::BlockTrack* track = e.Find(block);
  if (b == nullptr || track == nullptr) return ocp::kAllFaces;
  const double white = WhiteFaceHeading(b->X_BC.linear());
  if (!std::isfinite(white)) return ocp::kAllFaces;
  // Both headings turn at the table's rate: compare them at the sample's time.
  const double yaw = BlockMotionInBase(e, *track, ctx.memory.X_BW()).Yaw(b->latest.capture_time_s);
  const double quarter = M_PI / 2;
  const long k = std::lround((TopGraspYawForWhiteOnTop(white) - yaw) / quarter);
  return 1u << unsigned(((k % 4) + 4) % 4);
}

bool OptimalPolicy::Contested(const SkillContext& ctx, const RememberedBlock& b) const {
  const Eigen::Vector3d& p = b.X_BC.translation();
  return ctx.opponent.ReachDistanceTo(p, options_.opponent_reach_z_m) <
             options_.opponent_clearance_m ||
         (ctx.opponent.active() &&
          (ctx.opponent.gripper_B() - p).head<2>().norm() < options_.opponent_race_m);
}

std::vector<TableBlock> OptimalPolicy::UntrackedTableBlocks(const SkillContext& ctx) const {
  // Carried by the table since they were seen: turned by omega dt about
  // its axis.
  const estimators::TurntableEstimate& e = ctx.tracker.estimate();
  std::vector<TableBlock> untracked;
  for (const RememberedBlock& b : ctx.memory.blocks()) {
    if (b.place != BlockPlace::kTurntable || e.Find(b.name) != nullptr) continue;
    const double turn = e.omega_rad_per_s * (ctx.obs.t_s - b.latest.capture_time_s);
    const Eigen::Vector2d r = b.latest.X_WB.translation().head<2>() - e.center_m;
    untracked.push_back({b.name, e.center_m + Eigen::Rotation2Dd(turn) * r,
                         estimators::CubeYaw(b.latest.X_WB.linear()) + turn});
  }
  return untracked;
}

std::unique_ptr<Skill> OptimalPolicy::DecideIntercept(SkillContext& ctx) {
  if (!ctx.tracker.has_estimate() || options_.blocks == BlockSet::kStaticOnly) return nullptr;
  // The tracked blocks on the table, the opponent's arm clear of them, the
  // nearest to the own base first (a failed plan hands over to the next
  // within the tick).
  // Blocks no face of which the open fingers can come down on (the
  // planner's kNoStart) are pushed apart when nothing else can be taken.
  const double half_opening = model().gripper.HalfOpeningM(options_.intercept_open_mm);
  const std::vector<TableBlock> untracked = UntrackedTableBlocks(ctx);
  const std::vector<std::string> graspable = GraspableBlocks(
      model().gripper, half_opening, ctx.tracker.estimate(), ctx.obs.t_s, untracked);
  std::vector<const RememberedBlock*> candidates;
  std::vector<std::string> clustered;
  for (const estimators::BlockTrack& track : ctx.tracker.estimate().tracks) {
    const RememberedBlock* b = ctx.memory.Find(track.name);
    if (b == nullptr || b->place != BlockPlace::kTurntable) continue;
    const auto failed = failed_at_s_.find(b->name);
    if (failed != failed_at_s_.end() && ctx.obs.t_s - failed->second < kRetryAfterS) continue;
    if (Contested(ctx, *b)) continue;
    if (std::find(graspable.begin(), graspable.end(), b->name) == graspable.end()) {
      clustered.push_back(b->name);
      continue;
    }
    candidates.push_back(b);
  }
  // Nothing to go for while the other arm is at the table: yielding to it
  // (a block under its hand may also have been pushed off its track, or
  // have failed a plan a moment ago, and be skipped for that).
  for (const RememberedBlock& b : ctx.memory.blocks()) {
    if (!candidates.empty() || yielding_) break;
    yielding_ = b.place == BlockPlace::kTurntable && Contested(ctx, b);
  }
  std::sort(
      candidates.begin(), candidates.end(), [](const RememberedBlock* a, const RememberedBlock* b) {
        return a->X_BC.translation().head<2>().norm() < b->X_BC.translation().head<2>().norm();
      });
  for (const RememberedBlock* b : candidates) {
    InterceptOptions io;
    io.squeeze_mm = options_.squeeze_mm;
    io.open_mm = options_.intercept_open_mm;
    io.opponent_race_m = options_.opponent_race_m;
    return std::make_unique<InterceptSkill>(b->name, *planner_, WhiteFaceMask(ctx, b->name), io);
  }
  // (Not while the opponent is at the table: the blocks a push carries
  // may be the ones under its hand.)
  if (options_.nudge_clusters && !clustered.empty() && !yielding_) {
    const std::optional<Nudge> nudge =
        ChooseNudge(model().gripper, half_opening, ctx.tracker.estimate(), ctx.obs.t_s, clustered,
                    untracked, options_.nudge.nudge);
    if (nudge) {
      NudgeSkillOptions o = options_.nudge;
      o.opponent_race_m = options_.opponent_race_m;
      return std::make_unique<NudgeSkill>(*nudge, *planner_, o);
    }
  }
  return nullptr;
}

void OptimalPolicy::Finished(Skill& skill, SkillStatus status, SkillContext& ctx) {
  const double t = ctx.obs.t_s;
  if (auto* pick = dynamic_cast<PlatformPickSkill*>(&skill)) {
    const bool from_goal = !goal_pick_target_.empty() && skill.target() == goal_pick_target_;
    stats().goal_picks += from_goal ? 1 : 0;
    if (status == SkillStatus::kSucceeded) {
      holding_ = pick->held();
      held_from_side_ = dynamic_cast<SidePickSkill*>(&skill) != nullptr;
    } else {
      if (from_goal) ++goal_pick_failures_[skill.target()];
      failed_at_s_[skill.target()] = t;
      ctx.arm.set_gripper_mm(30.0);
    }
    return;
  }
  if (auto* intercept = dynamic_cast<InterceptSkill*>(&skill)) {
    if (status == SkillStatus::kSucceeded) {
      holding_ = intercept->held();
      held_from_side_ = false;
    } else {
      // A race refused is no failure of the block: soon again. A block
      // whose plans keep failing is tried ever less often, 3, 6, then 12 s
      // after (against the rammer blocks it knocked about failed 60 plans
      // of 74 in tuning seed 7, 166 ms each at the median).
      const bool plan_failed = intercept->failure().rfind("interception plan:", 0) == 0;
      int& in_a_row = plan_failures_in_a_row_[intercept->target()];
      in_a_row = plan_failed ? in_a_row + 1 : 0;
      const double wait_s = kRetryAfterS * double(1 << std::min(2, std::max(0, in_a_row - 1)));
      failed_at_s_[intercept->target()] = intercept->race_refused()
                                              ? t - kRetryAfterS + options_.race_retry_s
                                              : t + wait_s - kRetryAfterS;
      ctx.arm.set_gripper_mm(30.0);
      retreat_ = intercept->backed_off();
    }
    return;
  }
  if (auto* nudge = dynamic_cast<NudgeSkill*>(&skill)) {
    if (status == SkillStatus::kFailed) {
      failed_at_s_[nudge->target()] = t;
      retreat_ = nudge->backed_off();
    }
    ctx.arm.set_gripper_mm(30.0);
    return;
  }
  if (auto* place = dynamic_cast<PlaceSkill*>(&skill)) {
    if (status == SkillStatus::kSucceeded && place->expected_place() != BlockPlace::kOwnGoal) {
      parked_.insert(place->target());
      holding_.reset();
      ctx.arm.set_gripper_mm(30.0);
      return;
    }
    // A set-down that failed (at the edge of the reach, the grip measured
    // in the carry can put the descent or the retreat out of it) is not
    // tried at the same spot again.
    if (status == SkillStatus::kFailed && place->expected_place() != BlockPlace::kOwnGoal) {
      failed_parking_B_.push_back(place->p_B_target());
    }
    // A place that failed before letting go keeps the block for another
    // try, a few times; the block is let go only where it was (a drop).
    const RememberedBlock* b = ctx.memory.Find(place->target());
    if (status == SkillStatus::kFailed && !place->released() && b != nullptr &&
        b->place == BlockPlace::kHeld && ++place_failures_ < kMaxPlaceFailures) {
      return;
    }
    if (status == SkillStatus::kFailed && !place->released()) {
      ++stats().drops;
      // A block that could not be placed twice over is left alone.
      if (++drops_of_[place->target()] >= 2) failed_at_s_[place->target()] = 1e9;
    }
    place_failures_ = 0;
    holding_.reset();
    ctx.arm.set_gripper_mm(30.0);
  }
}

}  // namespace lynxstack::control
