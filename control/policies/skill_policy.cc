#include "lynxstack/control/policies/skill_policy.h"

#include <algorithm>
#include <chrono>

#include "lynxstack/control/belief/tower.h"

namespace lynxstack::control {

SkillPolicy::SkillPolicy(Team team, const ServoOptions& servo, bool use_tracker,
                         const estimators::TrackerOptions& tracker, const OpponentOptions& opponent)
    : team_(team),
      model_(LynxModel::Al5d()),
      arm_(model_, servo),
      memory_(team),
      opponent_(model_, team, opponent),
      use_tracker_(use_tracker),
      tracker_(tracker) {}

std::optional<RateBelief> SkillPolicy::turntable_rate() const {
  if (!use_tracker_ || !tracker_.has_estimate()) return std::nullopt;
  return RateBelief{tracker_.estimate().omega_rad_per_s, tracker_.omega_std_rad_per_s()};
}

std::optional<Eigen::Vector3d> SkillPolicy::planned_grasp_W() const {
  if (!skill_) return std::nullopt;
  const std::optional<Eigen::Vector3d> p_B = skill_->planned_grasp_B();
  if (!p_B) return std::nullopt;
  return X_WBase(team_) * *p_B;
}

JointCommand SkillPolicy::Step(const Observation& o) {
  const auto step_start = std::chrono::steady_clock::now();
  if (!started_) {
    // The course starts every arm at rest under the set-point q = 0.
    arm_.Reset(o.t_s, o.own.q, JointVector::Zero());
    started_ = true;
  }
  if (last_tick_stalled_) stall_run_s_ += o.t_s - last_t_s_;
  last_t_s_ = o.t_s;
  history_.Add(o.t_s, o.own.q);
  memory_.Update(o, model_, history_, arm_.gripper_mm() < 10.0);
  opponent_.Update(o, memory_);
  if (use_tracker_ && !o.blocks.empty()) {
    const auto start = std::chrono::steady_clock::now();
    tracker_.Update(o.blocks);
    stats_.estimator_update_ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
            .count());
    ++stats_.estimator_updates;
    // The tracker's fit measures the sensing's noise (it widens its sigma
    // when the data refute the assumed one); the memory allows for it.
    memory_.set_position_sigma_m(tracker_.position_sigma_m());
  }
  // Towers that lose blocks nobody took fell (a block lifted off one by
  // the own gripper would be held).
  const std::vector<Eigen::Vector2d> sites = TowerSitesB(team_);
  int tower = 0;
  for (std::size_t k = 0; k < sites.size(); ++k) {
    tower += int(ViewTower(memory_, sites[k], 0.5, 0.003, TowerSiteRadiusM(k)).blocks.size());
  }
  bool holding_from_goal = false;
  for (const RememberedBlock& b : memory_.blocks()) {
    holding_from_goal |= b.place == BlockPlace::kHeld && b.p_B_mean.z() > GoalCenterB(team_).z();
  }
  // A fall lasts: the towers lower than before for half a second (a block
  // just let go still settles, and its averaged centre with it, for a few
  // ticks). Counted once, until the towers grow again.
  if (tower >= tower_blocks_ || holding_from_goal) {
    if (tower > tower_blocks_) tower_fell_ = false;
    tower_blocks_ = tower;
    shrunk_since_s_ = -1.0;
  } else if (shrunk_since_s_ < 0.0) {
    shrunk_since_s_ = o.t_s;
  } else if (o.t_s - shrunk_since_s_ >= kFallLastsS) {
    if (!tower_fell_) ++stats_.towers_toppled;
    tower_fell_ = true;
    tower_blocks_ = tower;
    shrunk_since_s_ = -1.0;
  }
  SkillContext ctx{o, memory_, history_, tracker_, opponent_, arm_, stats_};
  Observed(ctx);
  // A skill that ends hands over to the next within the same tick (at most
  // a few, so a policy that keeps failing cannot loop).
  for (int k = 0; k < 3; ++k) {
    if (!skill_) {
      skill_ = Decide(ctx);
      skill_start_s_ = o.t_s;
      if (skill_) {
        if (!stats_.skills.empty()) {
          stats_.longest_stall_s = std::max(stats_.longest_stall_s, stall_run_s_);
        }
        stall_run_s_ = 0.0;
      }
    }
    if (!skill_) break;
    const SkillStatus status = skill_->Step(ctx);
    if (status == SkillStatus::kRunning) break;
    if (status == SkillStatus::kFailed) ++stats_.skill_failures;
    stats_.skills.push_back({skill_start_s_, o.t_s, skill_->name(), skill_->target(),
                             status == SkillStatus::kSucceeded, skill_->failure_detail()});
    Finished(*skill_, status, ctx);
    skill_.reset();
  }
  last_tick_stalled_ = !skill_ && !YieldingToOpponent();
  stats_.trailing_stall_s = skill_ || stats_.skills.empty() ? 0.0 : stall_run_s_;
  JointCommand c = arm_.Command(o);
  if (!c.q_ref.allFinite() || !std::isfinite(c.gripper_mm)) {
    ++stats_.safe_holds;
    c.q_ref = o.own.q;
    c.gripper_mm = std::isfinite(c.gripper_mm) ? c.gripper_mm : o.own.gripper_mm;
    arm_.Reset(o.t_s, o.own.q, o.own.q);
  }
  c.qd_ref.setZero();
  stats_.step_ms.push_back(
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - step_start)
          .count());
  return c;
}

}  // namespace lynxstack::control
