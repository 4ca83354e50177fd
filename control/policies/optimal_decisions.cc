// The optimal policy's choices (optimal_policy.h): which block to pick and
// how, where to place or set down the one it holds, which turntable block
// to intercept or push apart, and the waits between.

#include <algorithm>
#include <cmath>
#include <limits>

#include "lynxstack/control/belief/tower.h"
#include "lynxstack/control/belief/turntable_prediction.h"
#include "lynxstack/control/motion/grasp_geometry.h"
#include "lynxstack/control/policies/optimal_policy.h"
#include "lynxstack/control/policies/parking.h"
#include "lynxstack/control/policies/pick_clearance.h"
#include "lynxstack/control/skills/intercept_skill.h"
#include "lynxstack/control/skills/move_skill.h"
#include "lynxstack/control/skills/nudge_skill.h"
#include "lynxstack/control/skills/pick_skill.h"
#include "lynxstack/control/skills/place_skill.h"
#include "lynxstack/control/skills/placement.h"
#include "lynxstack/core/cube_grasps.h"
#include "lynxstack/core/geometry.h"
#include "lynxstack/core/inverse_kinematics.h"

namespace lynxstack::control {

OptimalPolicy::Job OptimalPolicy::DecidePick(SkillContext& ctx, bool parked_in_race) {
  // Blocks that could be taken but not put on the tower (fallen blocks
  // beside it in the way of every descent) go on the next one.
  for (;;) {
    bool no_placement = false;
    Job pick = DecidePickForTower(ctx, parked_in_race, &no_placement);
    if (pick || !no_placement || !tower_.NextSite(ctx.memory, holding_.has_value(), stats()))
      return pick;
  }
}

OptimalPolicy::Job OptimalPolicy::DecidePickForTower(SkillContext& ctx, bool parked_in_race,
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
  const bool race = race_.On(ctx) && !parked_in_race;
  const std::set<std::string> standing = tower_.StandingGoalBlocks(ctx.memory);
  for (const RememberedBlock& b : ctx.memory.blocks()) {
    if (b.place == BlockPlace::kOwnGoal) {
      const std::optional<GoalPick> g = rebuild_.Best(ctx, b, standing, tower_, retries_);
      if (g && g->cost < best.cost) best = {&b, g->grasp, g->cost, g->side};
      continue;
    }
    // Own statics, and turntable blocks parked on the own platforms once
    // the turntable is no longer contested (above the statics).
    const bool parked = parked_.count(b.name) > 0;
    if (parked ? race : (b.kind != BlockKind::kStatic || b.owner != team())) continue;
    if (!parked && options_.blocks == BlockSet::kDynamicOnly) continue;
    if (b.place != BlockPlace::kOwnStaticA && b.place != BlockPlace::kOwnStaticB) continue;
    if (!retries_.MayTry(b.name, t)) continue;
    CubeGraspOptions go;
    go.include_side_grasps = false;
    go.q_reference = q_ref;
    Eigen::Isometry3d X_BC = b.X_BC;
    X_BC.translation() = b.p_B_mean;
    // Top grasps whose lift ends within reach (at the edge of the reach a
    // grasp can be, its lift not).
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
      const std::optional<PlacementChoice> place = tower_.Place(X_EC, at.solutions.front());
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
      const std::optional<PlacementChoice> place = tower_.Place(X_EC, g.q);
      placeable |= place.has_value();
      if (!place) continue;
      const double cost = later + (place->white_up ? 0.0 : 10.0) + (g.q - q_ref).norm();
      if (cost < best.cost) best = {&b, g, cost, false};
    }
    *no_placement |= !placeable;
  }
  if (best.block == nullptr) return {};
  PickOptions po;
  po.squeeze_mm = options_.squeeze_mm;
  holding_.reset();
  // (Counted when it ends: Decide may run an interception instead.)
  const bool from_goal = best.block->place == BlockPlace::kOwnGoal;
  rebuild_.Decided(from_goal ? best.block->name : "");
  if (from_goal && !best.side) po = rebuild_.pick_options();
  if (best.side) {
    SidePickOptions so;
    so.pick = po;
    return {std::make_unique<SidePickSkill>(best.block->name, best.block->p_B_mean,
                                            Obstacles(ctx.memory, best.block->name), so),
            Task::kSidePick};
  }
  return {std::make_unique<TopPickSkill>(best.block->name, best.grasp.X_BE, best.grasp.q,
                                         Obstacles(ctx.memory, best.block->name), po),
          Task::kPick};
}

OptimalPolicy::Job OptimalPolicy::DecidePlace(SkillContext& ctx) {
  const double t = ctx.obs.t_s;
  std::optional<PlacementChoice> place = tower_.Place(holding_->X_EC, ctx.arm.ReferenceQ(t));
  while (!place && tower_.NextSite(ctx.memory, holding_.has_value(), stats())) {
    place = tower_.Place(holding_->X_EC, ctx.arm.ReferenceQ(t));
  }
  if (!place) {
    holding_.reset();  // nowhere to put it: let go where it is (counted as a drop)
    ++stats().drops;
    ctx.arm.set_gripper_mm(30.0);
    return {};
  }
  return {std::make_unique<PlaceSkill>(*holding_, tower_.view().next_B, place->R_BE,
                                       place->stacking_grip, Obstacles(ctx.memory, holding_->name),
                                       tower_.place_options(), carry_planner_.get()),
          Task::kPlace};
}

OptimalPolicy::Job OptimalPolicy::DecidePark(SkillContext& ctx, bool white_side_only) {
  // A regrasp's set-down is a choice, not a race's: 15 mm inside the plate's
  // edges, not 5 (a static set down 4 mm inside can be pushed off by the
  // fingers coming down to take it again).
  const std::optional<ParkingChoice> spot = ChooseParking(
      model(), holding_->X_EC, ctx.memory, holding_->name, ctx.arm.ReferenceQ(ctx.obs.t_s),
      place_options_, failed_parking_B_, white_side_only ? 0.015 : 0.005);
  if (!spot || (white_side_only && !spot->white_side)) return {};
  PlaceOptions po = place_options_;
  po.expected_place =
      spot->platform == PlatformKind::kStaticA ? BlockPlace::kOwnStaticA : BlockPlace::kOwnStaticB;
  return {
      std::make_unique<PlaceSkill>(*holding_, spot->p_B, spot->R_BE, spot->stacking_grip,
                                   Obstacles(ctx.memory, holding_->name), po, carry_planner_.get()),
      Task::kPark, spot->p_B};
}

OptimalPolicy::Job OptimalPolicy::DecideIntercept(SkillContext& ctx) {
  if (!ctx.tracker.has_estimate() || options_.blocks == BlockSet::kStaticOnly) return {};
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
    if (!retries_.MayTry(b->name, ctx.obs.t_s)) continue;
    if (race_.Contested(ctx, *b)) continue;
    if (std::find(graspable.begin(), graspable.end(), b->name) == graspable.end()) {
      clustered.push_back(b->name);
      continue;
    }
    candidates.push_back(b);
  }
  if (GivingWay(ctx, !candidates.empty())) return {};
  // Nothing to go for while the other arm is at the table: yielding to it
  // (a block under its hand may also have been pushed off its track, or
  // have failed a plan a moment ago, and be skipped for that).
  for (const RememberedBlock& b : ctx.memory.blocks()) {
    if (!candidates.empty() || yielding_) break;
    yielding_ = b.place == BlockPlace::kTurntable && race_.Contested(ctx, b);
  }
  std::sort(
      candidates.begin(), candidates.end(), [](const RememberedBlock* a, const RememberedBlock* b) {
        return a->X_BC.translation().head<2>().norm() < b->X_BC.translation().head<2>().norm();
      });
  for (const RememberedBlock* b : candidates) {
    InterceptOptions io;
    io.squeeze_mm = options_.squeeze_mm;
    io.open_mm = options_.intercept_open_mm;
    if (race_.On(ctx)) io.race_refused_within_m = options_.race.opponent_race_m;
    return {std::make_unique<InterceptSkill>(b->name, *planner_, WhiteFaceMask(ctx, b->name), io),
            Task::kIntercept};
  }
  // (Not while the opponent is at the table: the blocks a push carries
  // may be the ones under its hand.)
  if (options_.nudge_clusters && !clustered.empty() && !yielding_) {
    const std::optional<Nudge> nudge =
        ChooseNudge(model().gripper, half_opening, ctx.tracker.estimate(), ctx.obs.t_s, clustered,
                    untracked, options_.nudge.nudge);
    if (nudge) {
      NudgeSkillOptions o = options_.nudge;
      o.opponent_race_m = options_.race.opponent_race_m;
      return {std::make_unique<NudgeSkill>(*nudge, *planner_, o), Task::kNudge};
    }
  }
  return {};
}

bool OptimalPolicy::GivingWay(const SkillContext& ctx, bool about_to_start) {
  // Blue's look before it sets off for the table (blue_gives_way_s): while
  // the other arm, a racer, is off the table (its gripper beyond the
  // table's edge by 5 cm), where it may set off for it in this same tick.
  const double t = ctx.obs.t_s;
  // A look broken off (another job in between) begins again.
  if (t - look_last_s_ > 0.05) look_from_s_ = std::numeric_limits<double>::quiet_NaN();
  look_last_s_ = t;
  if (about_to_start && team() == Team::kBlue && race_.On(ctx)) {
    const Eigen::Vector3d g_W = ctx.memory.X_BW().inverse() * ctx.opponent.gripper_B();
    if (g_W.head<2>().norm() > course::kTurntableRadiusM + 0.05) {
      if (!std::isfinite(look_from_s_)) look_from_s_ = t;
      if (t - look_from_s_ < options_.blue_gives_way_s - 1e-9) return true;
    }
  }
  look_from_s_ = std::numeric_limits<double>::quiet_NaN();
  return false;
}

OptimalPolicy::Job OptimalPolicy::MoveToReady(SkillContext& ctx) {
  if (at_ready_) return {};  // there: hold
  at_ready_ = true;
  // Gripper down just outside the table on the own side, above its blocks
  // (out of the way of an opponent going for the centre).
  const Eigen::Vector3d c = ctx.memory.X_BW() * Eigen::Vector3d::Zero();
  const Eigen::Vector3d p = c - 0.11 * Eigen::Vector3d(c.x(), c.y(), 0).normalized() +
                            Eigen::Vector3d(0, 0, options_.ready_height_m);
  IkOptions ik;
  ik.q_reference = ctx.arm.ReferenceQ(ctx.obs.t_s);
  const IkResult r = SolveIk(model(), MakePose(TopGraspRotation(std::atan2(p.y(), p.x())), p), ik);
  if (!r.exact()) return {};
  return {std::make_unique<MoveSkill>(r.solutions.front(), Obstacles(ctx.memory, ""))};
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

bool OptimalPolicy::RegraspAffordable(const SkillContext& ctx, double reserve_s) const {
  if (!options_.regrasp_for_white || race_.On(ctx)) return false;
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

int OptimalPolicy::TurntableBlocksLeft(const SkillContext& ctx) const {
  int n = 0;
  for (const RememberedBlock& b : ctx.memory.blocks()) n += b.place == BlockPlace::kTurntable;
  return n;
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

}  // namespace lynxstack::control
