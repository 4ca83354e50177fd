#include "lynxstack/control/policies/seed_policy.h"

#include <cmath>
#include <limits>

#include "lynxstack/control/belief/tower.h"
#include "lynxstack/control/skills/seed_skills.h"
#include "lynxstack/core/cube_grasps.h"
#include "lynxstack/core/inverse_kinematics.h"
#include "lynxstack/estimators/turntable_model.h"

namespace lynxstack::control {
namespace {

constexpr double kSeedRetryAfterS = 3.0;
constexpr double kTwoPi = 2.0 * M_PI;

// Only the course's plain set-points: no lead, no feed-forward, no bias.
ServoOptions PlainSetPoints() {
  ServoOptions s;
  s.lead = false;
  s.feed_forward = false;
  s.bias = false;
  return s;
}

// 1.3.1's polar coordinates of a block about the table's centre, in the
// robot's base frame: theta in [0, 2 pi).
void TablePolar(const BlockMemory& memory, const RememberedBlock& b, double* theta, double* r) {
  const Eigen::Vector3d c_B = memory.X_BW() * Eigen::Vector3d::Zero();
  const Eigen::Vector2d d = (b.X_BC.translation() - c_B).head<2>();
  *r = d.norm();
  *theta = std::atan2(d.y(), d.x());
  if (*theta < 0) *theta += kTwoPi;
}

bool InAngles(double theta, double lb, double ub) { return theta >= lb && theta <= ub; }

}  // namespace

SeedPolicy::SeedPolicy(Team team, const SeedPolicyOptions& options)
    : SkillPolicy(team, PlainSetPoints(), /*use_tracker=*/false), options_(options) {}

void SeedPolicy::RecordYaws(const SkillContext& ctx) {
  for (const BlockSample& s : ctx.obs.blocks) {
    std::vector<YawSample>& v = yaws_[s.name];
    const double yaw = estimators::CubeYaw(s.X_WB.linear());
    // Unwrapped across the quarter-turn symmetry.
    const double unwrapped =
        v.empty() ? yaw : v.back().yaw_rad + estimators::WrapQuarterTurn(yaw - v.back().yaw_rad);
    v.push_back({s.capture_time_s, unwrapped});
    while (v.size() > 2 && v.front().t_s < s.capture_time_s - 2.0 * options_.rate_baseline_s) {
      v.erase(v.begin());
    }
  }
}

void SeedPolicy::Observed(const SkillContext& ctx) { RecordYaws(ctx); }

double SeedPolicy::ObservedRate(const std::string& block) const {
  const auto it = yaws_.find(block);
  if (it == yaws_.end() || it->second.size() < 2) return 0.0;
  const std::vector<YawSample>& v = it->second;
  // The newest sample against the newest one at least a baseline older.
  const YawSample& last = v.back();
  for (auto k = v.rbegin(); k != v.rend(); ++k) {
    if (last.t_s - k->t_s >= options_.rate_baseline_s) {
      return (last.yaw_rad - k->yaw_rad) / (last.t_s - k->t_s);
    }
  }
  const YawSample& first = v.front();
  return last.t_s > first.t_s ? (last.yaw_rad - first.yaw_rad) / (last.t_s - first.t_s) : 0.0;
}

std::unique_ptr<Skill> SeedPolicy::Decide(SkillContext& ctx) {
  const double t = ctx.obs.t_s;
  if (holding_) return std::make_unique<SeedStack>(held_block_, options_);
  const auto recently_failed = [&](const std::string& name) {
    const auto f = failed_at_s_.find(name);
    return f != failed_at_s_.end() && t - f->second < kSeedRetryAfterS;
  };

  // 1.3.1: the ideal dynamic block by domain, nearest the centre within it.
  const RememberedBlock* dynamic = nullptr;
  int dynamic_rank = 4;
  double dynamic_r = std::numeric_limits<double>::infinity();
  for (const RememberedBlock& b : ctx.memory.blocks()) {
    if (b.kind != BlockKind::kDynamic || b.place != BlockPlace::kTurntable) continue;
    if (options_.blocks == BlockSet::kStaticOnly) continue;
    if (recently_failed(b.name)) continue;
    double theta, r;
    TablePolar(ctx.memory, b, &theta, &r);
    const int rank =
        (InAngles(theta, options_.theta_lb1_rad, options_.theta_ub1_rad) || r <= options_.r_max_m)
            ? 1
        : InAngles(theta, options_.theta_lb2_rad, options_.theta_ub1_rad) ? 2
                                                                          : 3;
    if (rank < dynamic_rank || (rank == dynamic_rank && r < dynamic_r)) {
      dynamic = &b;
      dynamic_rank = rank;
      dynamic_r = r;
    }
  }
  const auto go_dynamic = [&]() -> std::unique_ptr<Skill> {
    const std::string name = dynamic->name;
    return std::make_unique<SeedDynamicPick>(
        name, [this, name] { return ObservedRate(name); }, options_);
  };
  if (dynamic != nullptr && dynamic_rank <= 2) return go_dynamic();

  // 1.2.1: the ideal static block by where its white face can end.
  bool goal_empty = true;
  for (const RememberedBlock& b : ctx.memory.blocks()) {
    if (b.place == BlockPlace::kOwnGoal) goal_empty = false;
  }
  struct Candidate {
    const RememberedBlock* block = nullptr;
    CubeGrasp grasp;
    int rank = 99;
    double distance = std::numeric_limits<double>::infinity();
  } best;
  for (const RememberedBlock& b : ctx.memory.blocks()) {
    if (b.kind != BlockKind::kStatic || b.owner != team()) continue;
    if (options_.blocks == BlockSet::kDynamicOnly) continue;
    if (b.place != BlockPlace::kOwnStaticA && b.place != BlockPlace::kOwnStaticB) continue;
    if (recently_failed(b.name)) continue;
    Eigen::Isometry3d X_BC = b.X_BC;
    X_BC.translation().z() += options_.platform_z_comp_m;
    CubeGraspOptions go;
    go.q_reference = ctx.obs.own.q;
    for (const CubeGrasp& g : FeasibleCubeGrasps(model(), X_BC, go)) {
      const Eigen::Vector3d white = b.X_BC.linear().col(2);
      const Eigen::Vector3d y_E = g.X_BE.linear().col(1);
      int rank;
      if (g.kind == GraspKind::kSide) {
        rank = 10 + (b.white_up() ? 0 : 1);  // 1.2.3: only when nothing else is left
      } else if (goal_empty) {
        rank = b.white_up() ? 0 : y_E.dot(white) > 0.9 ? 1 : y_E.dot(white) < -0.9 ? 2 : 3;
      } else {
        rank = y_E.dot(white) > 0.9 ? 0 : y_E.dot(white) < -0.9 ? 1 : 2;
      }
      // Among equals: the side grasp's "closest to the base", else the
      // nearest configuration.
      const double distance = g.kind == GraspKind::kSide ? b.X_BC.translation().head<2>().norm()
                                                         : (g.q - ctx.obs.own.q).norm();
      if (rank < best.rank || (rank == best.rank && distance < best.distance)) {
        best = {&b, g, rank, distance};
      }
    }
  }
  if (best.block != nullptr) {
    return std::make_unique<SeedStaticPick>(best.block->name, best.grasp.X_BE, best.grasp.q,
                                            options_);
  }
  if (dynamic != nullptr) return go_dynamic();
  return nullptr;
}

void SeedPolicy::Finished(Skill& skill, SkillStatus status, SkillContext& ctx) {
  // Decide stacks the block it holds and picks one otherwise: what just
  // ended was a pick unless a block was held.
  if (!holding_) {
    if (status == SkillStatus::kSucceeded) {
      holding_ = true;
      held_block_ = skill.target();
    } else {
      failed_at_s_[skill.target()] = ctx.obs.t_s;
      ctx.arm.set_gripper_mm(options_.open_mm);
    }
    return;
  }
  // After a stack, succeeded or not, the block is no longer held.
  holding_ = false;
  ctx.arm.set_gripper_mm(options_.open_mm);
}

}  // namespace lynxstack::control
