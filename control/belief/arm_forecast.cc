#include "lynxstack/control/belief/arm_forecast.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "lynxstack/control/belief/gripper_down.h"
#include "lynxstack/core/field_check.h"
#include "lynxstack/core/forward_kinematics.h"

namespace lynxstack::control {

const char* ToString(ArmHypothesis h) {
  switch (h) {
    case ArmHypothesis::kStill:
      return "still";
    case ArmHypothesis::kBrake:
      return "brake";
    case ArmHypothesis::kPeriodic:
      return "periodic";
    case ArmHypothesis::kGoal:
      return "goal";
    case ArmHypothesis::kPursuit:
      return "pursuit";
  }
  return "?";
}

bool ArmForecastOptions::IsValid(std::string* why) const {
  std::string rest_why;
  const bool rest_ok = rest.IsValid(&rest_why);
  FieldCheck check(why);
  check.Greater("horizon_s", horizon_s, 0.0)
      .Greater("step_s", step_s, 0.0)
      .Greater("prediction_interval_s", prediction_interval_s, 0.0)
      .Greater("score_window_s", score_window_s, 0.0)
      .Greater("weight_scale_m", weight_scale_m, 0.0)
      .AtLeast("min_weight", min_weight, 0.0)
      .AtMost("min_weight", min_weight, 1.0)
      .Greater("brake_rad_per_s2", brake_rad_per_s2, 0.0)
      .Greater("min_period_s", min_period_s, 0.0)
      .AtLeast("max_period_s", max_period_s, min_period_s)
      .Greater("period_window_s", period_window_s, 0.0)
      .AtLeast("history_s", history_s, max_period_s + period_window_s)
      .AtLeast("link_radius_m", link_radius_m, 0.0)
      .AtLeast("wrist_radius_m", wrist_radius_m, 0.0)
      .AtLeast("palm_radius_m", palm_radius_m, 0.0)
      .AtLeast("pad_radius_m", pad_radius_m, 0.0)
      .AtLeast("max_spread_m", max_spread_m, 0.0)
      .AtLeast("max_spread_rate_m_per_s", max_spread_rate_m_per_s, 0.0)
      .Greater("pursuit_step_s", pursuit_step_s, 0.0)
      .AtLeast("pursuit_min_gain_m", pursuit_min_gain_m, 0.0)
      .AtLeast("pursuit_min_own_motion_m", pursuit_min_own_motion_m, 0.0)
      .Greater("pursuit_min_evidence_s", pursuit_min_evidence_s, 0.0)
      .Greater("rest_score_window_s", rest_score_window_s, 0.0)
      .AtLeast("rest_region_margin_m", rest_region_margin_m, 0.0)
      .AtLeast("min_covered_samples", double(min_covered_samples), 1.0)
      .Nested("rest", rest_ok, rest_why);
  return check.ok();
}

ArmForecast::ArmForecast(const LynxModel& model, Team own, const ArmForecastOptions& options)
    : model_(model), options_(options), rest_clock_(options.rest) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("ArmForecastOptions: " + why);
  const Team other = own == Team::kRed ? Team::kBlue : Team::kRed;
  X_B_other_ = X_WBase(own).inverse() * X_WBase(other);
  p_B_table_axis_ = X_WBase(own).inverse() * Eigen::Vector3d::Zero();
  reach_radius_m_ = GripperDownReachM(model_);
}

std::array<Eigen::Vector3d, 3> ArmForecast::ScoredPoints(const JointVector& q) const {
  const LynxFramePoses f = ForwardKinematicsAllFrames(model_, q);
  return {X_B_other_ * f.X_BF[2].translation(), X_B_other_ * f.X_BF[4].translation(),
          X_B_other_ * f.X_BF[kNumArmJoints].translation()};
}

std::array<ocp::Capsule, ArmForecast::kLinkCapsules> ArmForecast::Links(const JointVector& q,
                                                                        double g_mm) const {
  return ocp::LynxLinkCapsules(model_, X_B_other_, q, g_mm,
                               {options_.link_radius_m, options_.wrist_radius_m,
                                options_.palm_radius_m, options_.pad_radius_m});
}

JointVector ArmForecast::History(double t_s) const {
  if (t_s <= history_.front().t_s) return history_.front().q;
  // Samples are a tick apart: find by bisection.
  auto it = std::lower_bound(history_.begin(), history_.end(), t_s,
                             [](const Sample& s, double t) { return s.t_s < t; });
  if (it == history_.end()) return history_.back().q;
  if (it == history_.begin()) return it->q;
  const Sample& b = *it;
  const Sample& a = *(it - 1);
  const double w = b.t_s > a.t_s ? (t_s - a.t_s) / (b.t_s - a.t_s) : 1.0;
  return (1 - w) * a.q + w * b.q;
}

JointVector ArmForecast::Predict(ArmHypothesis h, double tau_s) const {
  if (history_.empty()) return JointVector::Zero();
  const Sample& now = history_.back();
  const JointVector& q = now.q;
  const double tau = std::max(0.0, tau_s);
  JointVector out = q;
  switch (h) {
    case ArmHypothesis::kStill:
      break;
    case ArmHypothesis::kBrake: {
      const JointVector v =
          now.qd.cwiseMax(-model_.velocity_limits()).cwiseMin(model_.velocity_limits());
      const double a = options_.brake_rad_per_s2;
      for (int i = 0; i < kNumArmJoints; ++i) {
        const double s = std::min(tau, std::abs(v[i]) / a);
        out[i] += v[i] * s - 0.5 * a * (v[i] > 0 ? 1.0 : -1.0) * s * s;
      }
      break;
    }
    case ArmHypothesis::kPeriodic: {
      if (period_s_ <= 0.0) break;
      const double k = std::max(1.0, std::ceil(tau / period_s_ - 1e-9));
      out = History(now.t_s + tau - k * period_s_);
      break;
    }
    case ArmHypothesis::kGoal: {
      if (!has_goal_) break;
      const JointVector d = q_goal_ - q;
      const double dist = d.norm();
      if (dist < 1e-9) break;
      // Along the line to the goal at the speed it goes towards it now
      // (no less than the minimum, no faster than its limits allow).
      double speed = std::max(options_.goal_min_speed_rad_per_s, now.qd.dot(d) / dist);
      const JointVector dir = d / dist;
      for (int i = 0; i < kNumArmJoints; ++i) {
        if (std::abs(dir[i]) > 1e-9)
          speed = std::min(speed, model_.velocity_limits()[i] / std::abs(dir[i]));
      }
      out = q + std::min(dist, speed * tau) * dir;
      break;
    }
    case ArmHypothesis::kPursuit: {
      // The own gripper held: each joint runs to the aim at its limit.
      if (aims_.empty() || !aims_.back().ok) break;
      const JointVector step = model_.velocity_limits() * tau;
      out = q + (aims_.back().q - q).cwiseMax(-step).cwiseMin(step);
      break;
    }
  }
  return out.cwiseMax(model_.lower_limits()).cwiseMin(model_.upper_limits());
}

void ArmForecast::Update(double t_s, const ArmState& other,
                         const std::vector<Eigen::Vector3d>& goals_B,
                         const std::optional<Eigen::Vector3d>& own_gripper_B) {
  if (!std::isfinite(t_s) || !other.q.allFinite() || !other.qd.allFinite()) return;
  if (!history_.empty() && t_s <= history_.back().t_s) return;
  history_.push_back({t_s, other.q, other.qd, other.gripper_mm});
  while (history_.size() > 2 && history_.front().t_s < t_s - options_.history_s)
    history_.pop_front();
  if (own_gripper_B.has_value() && own_gripper_B->allFinite()) {
    own_track_.push_back({t_s, *own_gripper_B});
  } else {
    // A gap: the hindsight score needs an unbroken track, and what it
    // showed before is forgotten with it.
    own_track_.clear();
    aims_.clear();
    for (auto& d : errors_[std::size_t(int(ArmHypothesis::kPursuit))]) d.clear();
    chase_evidence_s_ = 0.0;
  }
  while (!own_track_.empty() && own_track_.front().t_s < t_s - options_.history_s)
    own_track_.pop_front();
  // The region of the rests' moves: its gripper over the turntable.
  const auto points = ScoredPoints(other.q);
  rest_clock_.Update(t_s, points,
                     (points[2] - p_B_table_axis_).head<2>().norm() <
                         course::kTurntableRadiusM + options_.rest_region_margin_m);
  Score(points);
  if (t_s - last_period_fit_s_ >= options_.period_refit_interval_s - 1e-9) {
    last_period_fit_s_ = t_s;
    FitPeriod();
  }
  if (t_s - last_prediction_s_ >= options_.prediction_interval_s - 1e-9) {
    last_prediction_s_ = t_s;
    ChooseGoal(goals_B);
    if (!own_track_.empty()) {
      Aim aim{t_s, false, other.q};
      aim.ok =
          GripperDownToward(model_, X_B_other_.inverse() * own_track_.back().p_B, other.q, &aim.q);
      aims_.push_back(aim);
      while (!aims_.empty() && aims_.front().t_s < t_s - options_.history_s) aims_.pop_front();
      ScorePursuit();
    }
    // (Hypotheses that agree share the points of the joints last
    // predicted: of an arm at rest, the still, periodic and goal ones, and
    // the brake's at zero velocity.)
    JointVector q_last = other.q;
    std::array<Eigen::Vector3d, 3> points_last = points;
    for (int h = 0; h < kNumArmHypotheses; ++h) {
      if (ArmHypothesis(h) == ArmHypothesis::kPursuit) continue;  // scored in hindsight
      for (int k = 0; k < int(kScoredHorizonsS.size()); ++k) {
        const double tau = kScoredHorizonsS[std::size_t(k)];
        const bool covered = t_s + tau <= rest_clock_.expected_end_s();
        const JointVector q = Predict(ArmHypothesis(h), tau);
        if (q != q_last) {
          q_last = q;
          points_last = ScoredPoints(q);
        }
        pending_.push_back({t_s + tau, h, k, covered, points_last});
      }
    }
  }
  Reweigh();
}

void ArmForecast::Score(const std::array<Eigen::Vector3d, 3>& actual) {
  const Sample& now = history_.back();
  // Due within half a tick: predictions are made on ticks, a horizon after.
  for (auto it = pending_.begin(); it != pending_.end();) {
    if (it->t_due_s > now.t_s + 0.5 * kControlPeriodS) {
      ++it;
      continue;
    }
    double e = 0.0;
    for (int j = 0; j < 3; ++j)
      e = std::max(e, (it->points_B[std::size_t(j)] - actual[std::size_t(j)]).norm());
    if (it->covered) {
      covered_errors_[std::size_t(it->hypothesis)].push_back({now.t_s, e});
    } else {
      errors_[std::size_t(it->hypothesis)][std::size_t(it->horizon)].push_back({now.t_s, e});
    }
    it = pending_.erase(it);
  }
  for (auto& per_h : errors_) {
    for (auto& d : per_h) {
      while (!d.empty() && d.front().t_s < now.t_s - options_.score_window_s) d.pop_front();
    }
  }
  for (auto& d : covered_errors_) {
    while (!d.empty() && d.front().t_s < now.t_s - options_.rest_score_window_s) d.pop_front();
  }
}

void ArmForecast::ScorePursuit() {
  // From the other arm's state a horizon ago, the chaser run on the aims
  // taken since (each held for its step), against where the arm is now.
  const Sample& now = history_.back();
  const std::array<Eigen::Vector3d, 3> actual = ScoredPoints(now.q);
  for (int k = 0; k < int(kScoredHorizonsS.size()); ++k) {
    const double t0 = now.t_s - kScoredHorizonsS[std::size_t(k)];
    if (t0 < history_.front().t_s - 1e-9 || t0 < aims_.front().t_s - 1e-9) continue;
    JointVector q = History(t0);
    auto aim = aims_.begin();
    for (double s = t0; s < now.t_s - 1e-9;) {
      while (aim + 1 != aims_.end() && (aim + 1)->t_s <= s + 1e-9) ++aim;
      const double h = std::min(options_.pursuit_step_s, now.t_s - s);
      if (aim->t_s <= s + 1e-9 && aim->ok) {
        const JointVector step = model_.velocity_limits() * h;
        q += (aim->q - q).cwiseMax(-step).cwiseMin(step);
      }
      s += h;
    }
    const std::array<Eigen::Vector3d, 3> predicted = ScoredPoints(q);
    double e = 0.0;
    for (int j = 0; j < 3; ++j)
      e = std::max(e, (predicted[std::size_t(j)] - actual[std::size_t(j)]).norm());
    errors_[std::size_t(int(ArmHypothesis::kPursuit))][std::size_t(k)].push_back({now.t_s, e});
  }
}

int ArmForecast::OwnGripperMotion() const {
  // Within the last second: 0 if the own gripper did not move (by
  // pursuit_min_own_motion_m), 2 if it moved and stayed within the other
  // arm's reach, 1 if it moved otherwise.
  if (own_track_.empty()) return 0;
  const Eigen::Vector3d& p = own_track_.back().p_B;
  const Eigen::Isometry3d X_other_B = X_B_other_.inverse();
  bool moved = false, in_reach = true;
  for (auto it = own_track_.rbegin(); it != own_track_.rend(); ++it) {
    if (it->t_s < own_track_.back().t_s - 1.0) break;
    in_reach = in_reach && (X_other_B * it->p_B).head<2>().norm() <= reach_radius_m_;
    moved = moved || (it->p_B - p).norm() >= options_.pursuit_min_own_motion_m;
  }
  return moved ? (in_reach ? 2 : 1) : 0;
}

double ArmForecast::rest_remaining_s() const {
  return history_.empty() ? 0.0 : std::max(0.0, rest_clock_.expected_end_s() - t_s());
}

double ArmForecast::Error(ArmHypothesis h, double tau_s) const {
  const auto& covered = covered_errors_[std::size_t(int(h))];
  if (tau_s < rest_remaining_s() && int(covered.size()) >= options_.min_covered_samples) {
    double e = 0.0;
    for (const Resolved& r : covered) e += r.error_m;
    return e / double(covered.size());
  }
  return HorizonError(h, tau_s);
}

double ArmForecast::HorizonError(ArmHypothesis h, double tau_s) const {
  const auto& per_h = errors_[std::size_t(int(h))];
  // (tau, error) knots: the origin, then each scored horizon measured.
  double t_prev = 0.0, e_prev = 0.0;
  for (int k = 0; k < int(kScoredHorizonsS.size()); ++k) {
    const double tk = kScoredHorizonsS[std::size_t(k)];
    const auto& d = per_h[std::size_t(k)];
    double ek;
    if (d.empty()) {
      ek = options_.prior_error_m_per_s * tk;
    } else {
      ek = 0.0;
      for (const Resolved& r : d) ek += r.error_m;
      ek /= double(d.size());
    }
    if (tau_s <= tk) return e_prev + (ek - e_prev) * (tau_s - t_prev) / (tk - t_prev);
    t_prev = tk;
    e_prev = ek;
  }
  return e_prev;  // beyond the last scored horizon: its error
}

void ArmForecast::Reweigh() {
  std::array<double, kNumArmHypotheses> score;
  double best = std::numeric_limits<double>::infinity();
  for (int h = 0; h < kNumArmHypotheses; ++h)
    score[std::size_t(h)] = 0.5 * (Error(ArmHypothesis(h), 0.5) + Error(ArmHypothesis(h), 1.0));
  // The chaser is believed once it has predicted best of all, by
  // pursuit_min_gain_m, for pursuit_min_evidence_s in all while the own
  // gripper moved (a chaser shows itself by following), and disbelieved
  // (the evidence cleared) once it predicted that much worse than holding
  // still while the own gripper moved within the arm's reach (it did not
  // follow). Scored in hindsight, the chaser knows the own gripper's track
  // as no forward hypothesis can, and an arm that heads for the table
  // when the own gripper does looks like one for a moment: hence the
  // margin over every other hypothesis, and the time.
  {
    const auto& e = errors_[std::size_t(int(ArmHypothesis::kPursuit))];
    const int p = int(ArmHypothesis::kPursuit);
    const double still = score[std::size_t(int(ArmHypothesis::kStill))];
    const int motion = OwnGripperMotion();
    const double dt =
        history_.size() > 1 ? history_.back().t_s - history_[history_.size() - 2].t_s : 0.0;
    if (!e[0].empty() && !e[1].empty() && motion > 0) {
      bool best_of_all = true;
      for (int h = 0; h < kNumArmHypotheses && best_of_all; ++h) {
        const bool counts = h != p && (h != int(ArmHypothesis::kPeriodic) || period_s_ > 0.0) &&
                            (h != int(ArmHypothesis::kGoal) || has_goal_);
        if (counts && score[std::size_t(h)] < score[std::size_t(p)] + options_.pursuit_min_gain_m)
          best_of_all = false;
      }
      if (best_of_all) chase_evidence_s_ += dt;
      if (motion == 2 && score[std::size_t(p)] >= still + options_.pursuit_min_gain_m)
        chase_evidence_s_ = 0.0;
    }
  }
  // A hypothesis that cannot predict (no period, no goal, no chase shown)
  // weighs nothing.
  const bool usable[kNumArmHypotheses] = {true, true, period_s_ > 0.0, has_goal_, pursuit_usable()};
  // (The best of the first four whether usable or not, and the chaser's
  // when usable: a common factor, which the normalisation removes.)
  for (int h = 0; h < kNumArmHypotheses; ++h)
    if (h != int(ArmHypothesis::kPursuit) || usable[h])
      best = std::min(best, score[std::size_t(h)]);
  double sum = 0.0;
  for (int h = 0; h < kNumArmHypotheses; ++h) {
    weights_[std::size_t(h)] =
        usable[h] ? std::exp(-(score[std::size_t(h)] - best) / options_.weight_scale_m) : 0.0;
    sum += weights_[std::size_t(h)];
  }
  for (double& w : weights_) w /= sum;
}

ArmHypothesis ArmForecast::most_likely() const {
  return ArmHypothesis(int(std::max_element(weights_.begin(), weights_.end()) - weights_.begin()));
}

void ArmForecast::ChooseGoal(const std::vector<Eigen::Vector3d>& goals_B) {
  has_goal_ = false;
  const Sample& now = history_.back();
  const double speed = now.qd.norm();
  // An arm at rest heads for nothing it shows: the still hypothesis's.
  if (speed < options_.goal_min_moving_rad_per_s) return;
  double best = -std::numeric_limits<double>::infinity();
  const Eigen::Isometry3d X_other_B = X_B_other_.inverse();
  for (const Eigen::Vector3d& g_B : goals_B) {
    if (!g_B.allFinite()) continue;
    JointVector q;
    const Eigen::Vector3d p = X_other_B * g_B + options_.goal_hover_m * Eigen::Vector3d::UnitZ();
    if (!GripperDownOver(model_, p, now.q, &q)) continue;
    const JointVector d = q - now.q;
    // The goal its velocity points at most.
    const double score = d.norm() > 1e-6 ? now.qd.dot(d) / (speed * d.norm()) : 1.0;
    if (score > best) {
      best = score;
      q_goal_ = q;
      has_goal_ = true;
    }
  }
}

ocp::ArmOccupancy ArmForecast::Occupancy() const {
  if (history_.empty()) return {};
  const ArmHypothesis top = most_likely();
  std::vector<ArmHypothesis> kept;
  for (int h = 0; h < kNumArmHypotheses; ++h) {
    if (ArmHypothesis(h) == ArmHypothesis::kPursuit && !pursuit_usable()) continue;
    if (ArmHypothesis(h) == top || weights_[std::size_t(h)] >= options_.min_weight)
      kept.push_back(ArmHypothesis(h));
  }
  // A believed chaser's reach, whatever its weight now (resting at the edge
  // of its reach, where it stops short of the model's aim, it can weigh
  // under min_weight): its base axis, from below the floor to above any
  // gripper-down pose, out to its reach and its pad.
  const bool chased = pursuit_usable();
  const ocp::Capsule reach{X_B_other_ * Eigen::Vector3d(0, 0, -0.5),
                           X_B_other_ * Eigen::Vector3d(0, 0, 0.6),
                           reach_radius_m_ + options_.pad_radius_m};
  const int steps = int(std::round(options_.horizon_s / options_.step_s)) + 1;
  const double remaining = rest_remaining_s();
  // (An arm that repeats is forecast by its period: its moves are known.)
  const bool clocked = std::isfinite(rest_clock_.expected_end_s()) && period_s_ <= 0.0;
  std::vector<std::vector<ocp::Capsule>> out(static_cast<std::size_t>(steps));
  // Each hypothesis's links at its last step's joints: an arm held still,
  // braked to rest or at its goal repeats them, and the links are the
  // forecast's cost.
  const double g_mm = history_.back().gripper_mm;
  std::array<std::optional<std::pair<JointVector, std::array<ocp::Capsule, kLinkCapsules>>>,
             kNumArmHypotheses>
      last_links;
  for (int k = 0; k < steps; ++k) {
    const double tau = k * options_.step_s;
    out[std::size_t(k)].reserve(kept.size() * kLinkCapsules + (chased ? 1 : 0));
    for (const ArmHypothesis h : kept) {
      double spread =
          std::min({options_.max_spread_m, options_.max_spread_rate_m_per_s * tau, Error(h, tau)});
      // From the rest's expected end: anywhere its moves go, as fast.
      if (clocked && tau >= remaining) {
        spread = std::max(spread, std::min(rest_clock_.longest_move_m(),
                                           rest_clock_.fastest_move_m_per_s() * (tau - remaining)));
      }
      const JointVector q = Predict(h, tau);
      auto& last = last_links[std::size_t(int(h))];
      if (!last.has_value() || last->first != q) last.emplace(q, Links(q, g_mm));
      for (ocp::Capsule c : last->second) {
        c.radius_m += spread;
        out[std::size_t(k)].push_back(c);
      }
    }
    if (chased) out[std::size_t(k)].push_back(reach);
  }
  return ocp::ArmOccupancy(t_s(), options_.step_s, std::move(out));
}

double ArmForecast::EarliestReachS(const Eigen::Vector3d& p_B) const {
  if (history_.empty()) return std::numeric_limits<double>::infinity();
  JointVector q;
  if (!GripperDownOver(model_, X_B_other_.inverse() * p_B, history_.back().q, &q))
    return std::numeric_limits<double>::infinity();
  return (q - history_.back().q).cwiseAbs().cwiseQuotient(model_.velocity_limits()).maxCoeff();
}

}  // namespace lynxstack::control
