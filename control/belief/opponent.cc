#include "lynxstack/control/belief/opponent.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "lynxstack/core/forward_kinematics.h"

namespace lynxstack::control {

OpponentView::OpponentView(const LynxModel& model, Team own_team, const OpponentOptions& options)
    : model_(model),
      options_(options),
      opponent_(own_team == Team::kRed ? Team::kBlue : Team::kRed),
      forecast_(model, own_team, options.forecast_options) {
  X_W_own_base_ = X_WBase(own_team);
  X_B_opponent_base_ = X_W_own_base_.inverse() * X_WBase(opponent_);
}

void OpponentView::Update(const Observation& o, const BlockMemory& memory) {
  const JointVector& q = o.opponent.q;
  if (!q.allFinite()) return;
  if (!started_) {
    q_start_ = q;
    started_ = true;
  }
  if ((q - q_start_).cwiseAbs().maxCoeff() > options_.active_after_rad) active_ = true;
  points_.clear();
  const JointVector q_ahead = (q + options_.lookahead_s * o.opponent.qd)
                                  .cwiseMax(model_.lower_limits())
                                  .cwiseMin(model_.upper_limits());
  for (const JointVector& qq : {q, q_ahead}) {
    const LynxFramePoses f = ForwardKinematicsAllFrames(model_, qq);
    // Shoulder (frame 1), elbow (2), wrist centre (4), gripper (5).
    const int chain[] = {1, 2, 4, 5};
    for (int k = 0; k + 1 < 4; ++k) {
      const Eigen::Vector3d a = X_B_opponent_base_ * f.X_BF[chain[k]].translation();
      const Eigen::Vector3d b = X_B_opponent_base_ * f.X_BF[chain[k + 1]].translation();
      for (int s = 0; s <= 4; ++s) points_.push_back(a + (b - a) * (s / 4.0));
    }
  }
  gripper_B_ = X_B_opponent_base_ * EndEffectorPose(model_, q).translation();
  {
    const Eigen::Vector3d g_W = X_W_own_base_ * gripper_B_;
    table_visits_.Update(o.t_s, g_W);
    if (g_W.head<2>().norm() < course::kTurntableRadiusM + 0.02 &&
        g_W.z() < course::kTurntableTopZM + course::kBlockEdgeM + 0.012) {
      last_reached_down_s_ = o.t_s;
    }
    for (PlatformKind kind : {PlatformKind::kStaticA, PlatformKind::kStaticB}) {
      const Eigen::Vector3d& top = FindPlatform(kind, opponent_).top_center_W;
      const Eigen::Vector2d d = (g_W - top).head<2>();
      if (std::abs(d.x()) < 0.5 * course::kPlatformSizeM &&
          std::abs(d.y()) < 0.5 * course::kPlatformSizeM &&
          g_W.z() < top.z() + course::kBlockEdgeM + 0.012) {
        reached_own_statics_ = true;
      }
    }
  }
  // Turntable blocks in its gripper or its goal are its.
  const Eigen::Isometry3d X_W_opponent_base = X_WBase(opponent_);
  const Platform& goal = FindPlatform(PlatformKind::kGoal, opponent_);
  for (const RememberedBlock& b : memory.blocks()) {
    if (b.kind != BlockKind::kDynamic) continue;
    if (std::find(taken_.begin(), taken_.end(), b.name) != taken_.end()) continue;
    const Eigen::Vector3d p_W = b.latest.X_WB.translation();
    const Eigen::Vector2d d = (p_W - goal.top_center_W).head<2>();
    const bool in_goal = std::abs(d.x()) < 0.5 * course::kPlatformSizeM &&
                         std::abs(d.y()) < 0.5 * course::kPlatformSizeM &&
                         p_W.z() > goal.top_center_W.z();
    const bool in_gripper =
        (p_W - X_W_opponent_base * EndEffectorPose(model_, q).translation()).norm() < 0.015 &&
        p_W.z() > course::kTurntableTopZM + course::kBlockEdgeM;
    if (in_goal || in_gripper) taken_.push_back(b.name);
  }
  if (options_.forecast) UpdateForecast(o, memory);
}

void OpponentView::UpdateForecast(const Observation& o, const BlockMemory& memory) {
  std::vector<Eigen::Vector3d> goals_B;
  for (const RememberedBlock& b : memory.blocks()) goals_B.push_back(b.X_BC.translation());
  const Eigen::Vector3d own_gripper_B = EndEffectorPose(model_, o.own.q).translation();
  goals_B.push_back(own_gripper_B);
  forecast_.Update(o.t_s, o.opponent, goals_B, own_gripper_B);
  if (!forecast_.has_state()) return;
  if (occupancy_made_ && o.t_s - occupancy_.t0_s() < options_.occupancy_interval_s - 1e-9) return;
  occupancy_made_ = true;
  has_occupancy_ = false;
  occupancy_ = forecast_.Occupancy();
  const Eigen::Vector3d centre_B =
      X_W_own_base_.inverse() * Eigen::Vector3d(0.0, 0.0, course::kTurntableTopZM + 0.1);
  for (int k = 0; k < occupancy_.step_count() && !has_occupancy_; ++k) {
    for (const ocp::Capsule& c : occupancy_.step(k)) {
      if (ocp::CapsuleDistance(c, {}, centre_B) < options_.occupancy_reach_m) {
        has_occupancy_ = true;
        break;
      }
    }
  }
}

bool OpponentView::Holds(const RememberedBlock& b) const {
  return (X_W_own_base_.inverse() * b.latest.X_WB.translation() - gripper_B_).norm() < 0.04;
}

double OpponentView::DistanceTo(const Eigen::Vector3d& p_B) const {
  double d = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& p : points_) d = std::min(d, (p - p_B).norm());
  return d;
}

double OpponentView::take_rate_per_s(double t_s) const {
  if (!active()) return 0.0;
  // Its takes so far, with one expected take of the prior's worth of time.
  return (double(taken_.size()) + 1.0) / (std::max(t_s, 0.0) + options_.prior_take_interval_s);
}

}  // namespace lynxstack::control
