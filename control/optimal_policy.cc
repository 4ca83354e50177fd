#include "lynxstack/control/optimal_policy.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "lynxstack/control/grasp_geometry.h"
#include "lynxstack/control/intercept_skill.h"
#include "lynxstack/control/turntable_prediction.h"
#include "lynxstack/control/pick_skill.h"
#include "lynxstack/control/place_skill.h"
#include "lynxstack/control/placement.h"
#include "lynxstack/control/tower.h"
#include "lynxstack/core/cube_grasps.h"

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

}  // namespace

OptimalPolicy::OptimalPolicy(Team team, const OptimalPolicyOptions& options)
    : SkillPolicy(team, ServoOptions{}, /*use_tracker=*/true), options_(options),
      planner_(std::make_unique<ocp::InterceptionPlanner>(model(), [&] {
        ocp::InterceptionOptions o;
        o.approach_gripper_mm = options.intercept_open_mm;
        return o;
      }())) {}

OptimalPolicy::~OptimalPolicy() = default;

std::unique_ptr<Skill> OptimalPolicy::Decide(SkillContext& ctx) {
  if (holding_) return DecidePlace(ctx);
  return DecidePick(ctx);
}

std::unique_ptr<Skill> OptimalPolicy::DecidePick(SkillContext& ctx) {
  const double t = ctx.obs.t_s;
  const JointVector q_ref = ctx.arm.ReferenceQ(t);
  const TowerView tower = ViewTower(ctx.memory, GoalCenterB(team()).head<2>());
  struct Best {
    const RememberedBlock* block = nullptr;
    CubeGrasp grasp;
    double cost = std::numeric_limits<double>::infinity();
  } best;
  for (const RememberedBlock& b : ctx.memory.blocks()) {
    if (b.kind != BlockKind::kStatic || b.owner != team()) continue;
    if (options_.blocks == BlockSet::kDynamicOnly) continue;
    if (b.place != BlockPlace::kOwnStaticA && b.place != BlockPlace::kOwnStaticB) continue;
    const auto failed = failed_at_s_.find(b.name);
    if (failed != failed_at_s_.end() && t - failed->second < kRetryAfterS) continue;
    CubeGraspOptions go;
    go.include_side_grasps = false;
    go.q_reference = q_ref;
    Eigen::Isometry3d X_BC = b.X_BC;
    X_BC.translation() = b.p_B_mean;
    for (const CubeGrasp& g : FeasibleCubeGrasps(model(), X_BC, go)) {
      const Eigen::Isometry3d X_EC(g.X_BE.inverse() * X_BC);
      const std::optional<PlacementChoice> place =
          ChoosePlacement(model(), X_EC, tower.next_B, place_options_.release_gap_m,
                          place_options_.approach_height_m, g.q, GoalCenterB(team()));
      if (!place) continue;
      const double cost = (place->white_up ? 0.0 : 10.0) + (g.q - q_ref).norm();
      if (cost < best.cost) best = {&b, g, cost};
    }
  }
  if (best.block == nullptr) return DecideIntercept(ctx);
  PickOptions po;
  po.squeeze_mm = options_.squeeze_mm;
  holding_.reset();
  return std::make_unique<TopPickSkill>(best.block->name, best.grasp.X_BE, best.grasp.q,
                                        Obstacles(ctx.memory, best.block->name), po);
}

std::unique_ptr<Skill> OptimalPolicy::DecidePlace(SkillContext& ctx) {
  const double t = ctx.obs.t_s;
  const TowerView tower = ViewTower(ctx.memory, GoalCenterB(team()).head<2>());
  const std::optional<PlacementChoice> place =
      ChoosePlacement(model(), holding_->X_EC, tower.next_B, place_options_.release_gap_m,
                      place_options_.approach_height_m, ctx.arm.ReferenceQ(t), GoalCenterB(team()));
  if (!place) {
    holding_.reset();  // nowhere to put it: let go where it is (counted as a drop)
    ++stats().drops;
    ctx.arm.set_gripper_mm(30.0);
    return nullptr;
  }
  return std::make_unique<PlaceSkill>(*holding_, tower.next_B, place->R_BE, place->stacking_grip,
                                      Obstacles(ctx.memory, holding_->name), place_options_);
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

std::unique_ptr<Skill> OptimalPolicy::DecideIntercept(SkillContext& ctx) {
  if (!ctx.tracker.has_estimate() || options_.blocks == BlockSet::kStaticOnly) return nullptr;
  // The first tracked block on the table (a choice by time and value comes next).
  for (const estimators::BlockTrack& track : ctx.tracker.estimate().tracks) {
    const RememberedBlock* b = ctx.memory.Find(track.name);
    if (b == nullptr || b->place != BlockPlace::kTurntable) continue;
    const auto failed = failed_at_s_.find(b->name);
    if (failed != failed_at_s_.end() && ctx.obs.t_s - failed->second < kRetryAfterS) continue;
    InterceptOptions io;
    io.squeeze_mm = options_.squeeze_mm;
    io.open_mm = options_.intercept_open_mm;
    return std::make_unique<InterceptSkill>(b->name, *planner_, WhiteFaceMask(ctx, b->name), io);
  }
  return nullptr;
}

void OptimalPolicy::Finished(Skill& skill, SkillStatus status, SkillContext& ctx) {
  const double t = ctx.obs.t_s;
  if (auto* pick = dynamic_cast<TopPickSkill*>(&skill)) {
    if (status == SkillStatus::kSucceeded) {
      holding_ = pick->held();
    } else {
      failed_at_s_[pick->block()] = t;
      ctx.arm.set_gripper_mm(30.0);
    }
    return;
  }
  if (auto* intercept = dynamic_cast<InterceptSkill*>(&skill)) {
    if (status == SkillStatus::kSucceeded) {
      holding_ = intercept->held();
    } else {
      failed_at_s_[intercept->target()] = t;
      ctx.arm.set_gripper_mm(30.0);
    }
    return;
  }
  if (auto* place = dynamic_cast<PlaceSkill*>(&skill)) {
    // A place that failed before letting go keeps the block for another
    // try, a few times; the block is let go only where it was (a drop).
    const RememberedBlock* b = ctx.memory.Find(place->target());
    if (status == SkillStatus::kFailed && !place->released() && b != nullptr &&
        b->place == BlockPlace::kHeld && ++place_failures_ < kMaxPlaceFailures) {
      return;
    }
    if (status == SkillStatus::kFailed && !place->released()) ++stats().drops;
    place_failures_ = 0;
    holding_.reset();
    ctx.arm.set_gripper_mm(30.0);
  }
}

}  // namespace lynxstack::control
