// The other arm's forecast: on synthetic histories (held still, braking, a
// sine, heading for a goal) and on recorded matches against every built-in
// opponent (seeded): the hypotheses it weighs up, the period it fits, its
// error against horizon within stated bounds, and occupancy that holds the
// arm.

#include "lynxstack/control/belief/arm_forecast.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "lynxstack/control/belief/forecast_evaluation.h"
#include "lynxstack/core/forward_kinematics.h"
#include "lynxstack/match/other_arm_record.h"

namespace lynxstack::control {
namespace {

const LynxModel kModel = LynxModel::Al5d();

// The q-quantile, nearest rank.
double Quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[std::size_t(std::lround(q * double(v.size() - 1)))];
}

// The other (blue) arm's state at t, red's forecast fed at every tick to t_end.
template <typename F>
ArmForecast Fed(F state_at, double t_end, const std::vector<Eigen::Vector3d>& goals = {},
                const ArmForecastOptions& options = {}) {
  ArmForecast f(kModel, Team::kRed, options);
  for (int k = 0; k * kControlPeriodS <= t_end + 1e-9; ++k) {
    const double t = k * kControlPeriodS;
    f.Update(t, state_at(t), goals);
  }
  return f;
}

JointVector Pose() { return (JointVector() << 0.3, -0.2, 0.4, 0.1, 0.0).finished(); }

// A held-still arm is forecast still: the still (and braking, the same at
// rest) hypotheses weigh all, the occupancy is its links where they are,
// the radii the links' own (no error measured).
TEST(ArmForecast, AHeldStillArmIsForecastStill) {
  const JointVector q = Pose();
  const ArmForecast f = Fed(
      [&q](double) {
        ArmState s;
        s.q = q;
        return s;
      },
      4.0, {Eigen::Vector3d(0.25, 0.1, 0.06)});
  EXPECT_GT(f.weights()[0] + f.weights()[1], 0.999);
  EXPECT_EQ(f.period_s(), 0.0);
  const ocp::ArmOccupancy occ = f.Occupancy();
  ASSERT_GT(occ.step_count(), 10);
  EXPECT_NEAR(occ.t_end_s() - occ.t0_s(), 3.0, 1e-9);
  const auto links = f.Links(q);
  for (int k = 0; k < occ.step_count(); ++k) {
    for (int j = 0; j < occ.capsule_count(); ++j) {
      const ocp::Capsule& c = occ.step(k)[std::size_t(j)];
      const ocp::Capsule& l = links[std::size_t(j % ArmForecast::kLinkCapsules)];
      EXPECT_LT((c.a - l.a).norm() + (c.b - l.b).norm(), 1e-12);
      EXPECT_NEAR(c.radius_m, l.radius_m, 1e-12);
    }
  }
}

// Still for 0.8 to 1.7 s, then 0.5 s at 2 rad/s on its base, out and back
// by turns.
ArmState RestsAndSwings(double t) {
  static constexpr std::array<double, 8> rests_s = {0.8, 1.3, 1.0, 1.7, 0.9, 1.4, 1.1, 1.6};
  ArmState s;
  s.q = Pose();
  double t_move = 0.0, base = 0.0, dir = 1.0;
  for (std::size_t i = 0;; ++i) {
    t_move += rests_s[i % rests_s.size()];
    if (t < t_move) break;
    if (t < t_move + 0.5) {
      s.q[0] += base + dir * 2.0 * (t - t_move);
      s.qd[0] = dir * 2.0;
      return s;
    }
    base += dir * 1.0;
    dir = -dir;
    t_move += 0.5;
  }
  s.q[0] += base;
  return s;
}

// An arm that rests and moves in turn (still for 0.8 to 1.7 s, then 0.5 s
// at 2 rad/s on its base, out and back by turns), as the seed policy's
// does: every hypothesis misses its moves by centimetres, so the measured
// error passes the 5 cm cap. Each capsule's margin over its link's own
// radius is min(cap, max_spread_rate x tau, its hypothesis's error at tau)
// (the occupancy holds the kept hypotheses' links in their order); and the
// rate is what binds near term, the cap far term (from 1.3 s: the first
// step past 5 cm / 4 cm/s).
TEST(ArmForecast, TheMarginGrowsNoFasterThanTheSpreadRate) {
  const auto at = RestsAndSwings;
  // (No rest counted, so no rest clock: the next test has one.)
  ArmForecastOptions o;
  o.rest.min_rest_s = 5.0;
  // At 12.7 s: at rest, 1 s after its last move (no period fitted then:
  // the periodic hypothesis is not among the kept).
  const ArmForecast f = Fed(at, 12.7, {}, o);
  ASSERT_FALSE(std::isfinite(f.rest_clock().expected_end_s()));
  ASSERT_EQ(f.period_s(), 0.0);
  std::vector<ArmHypothesis> kept;
  for (int h = 0; h < kNumArmHypotheses; ++h) {
    if (ArmHypothesis(h) == f.most_likely() || f.weights()[std::size_t(h)] >= o.min_weight)
      kept.push_back(ArmHypothesis(h));
  }
  const ocp::ArmOccupancy occ = f.Occupancy();
  ASSERT_EQ(occ.capsule_count(), int(kept.size()) * ArmForecast::kLinkCapsules);
  const auto links = f.Links(f.Predict(ArmHypothesis::kStill, 0.0));
  int rate_bound = 0, cap_bound = 0;
  for (int k = 0; k < occ.step_count(); ++k) {
    const double tau = k * occ.dt_s();
    for (int j = 0; j < occ.capsule_count(); ++j) {
      const ArmHypothesis h = kept[std::size_t(j / ArmForecast::kLinkCapsules)];
      const double margin = occ.step(k)[std::size_t(j)].radius_m -
                            links[std::size_t(j % ArmForecast::kLinkCapsules)].radius_m;
      const double rate_m = o.max_spread_rate_m_per_s * tau, error_m = f.Error(h, tau);
      EXPECT_NEAR(margin, std::min({o.max_spread_m, rate_m, error_m}), 1e-12) << "step " << k;
      if (tau > 0.0 && rate_m < std::min(o.max_spread_m, error_m)) ++rate_bound;
      if (tau > 1.25 && error_m > o.max_spread_m) {
        ++cap_bound;
        EXPECT_NEAR(margin, o.max_spread_m, 1e-12) << "step " << k;
      }
    }
  }
  // The rate binds at every kept hypothesis's near-term steps, the cap at
  // its far ones.
  EXPECT_GE(rate_bound, int(kept.size()) * 5);
  EXPECT_GE(cap_bound, int(kept.size()) * 10);
}

// The same arm with its rests counted (the rest clock): at 12.7 s it has
// rested 1 s, longer than the shortest of its last six rests (0.9 s), so it may set off at
// once: each capsule's margin is the larger of the rule above and how far
// its moves went at their speed (the longest 1 rad swing of the base at 2
// rad/s), which binds from the first step and reaches the longest move.
TEST(ArmForecast, AnArmPastItsShortestRestMayMoveAsItsMovesWent) {
  const ArmForecastOptions o;
  const ArmForecast f = Fed(RestsAndSwings, 12.7);
  const RestClock& clock = f.rest_clock();
  ASSERT_TRUE(clock.resting());
  ASSERT_TRUE(std::isfinite(clock.expected_end_s()));
  // Its present rest began at 11.7 s and has outlasted the shortest of
  // its last six (0.9 s, seen 0.94).
  EXPECT_LT(clock.expected_end_s(), 12.7);
  EXPECT_EQ(f.rest_remaining_s(), 0.0);
  // The moves: 1 rad round the base, about 0.5 s each (with the probe's
  // ticks).
  const double L = clock.longest_move_m(), v = clock.fastest_move_m_per_s();
  EXPECT_GT(L, 0.1);
  EXPECT_NEAR(v, L / 0.5, 0.2 * L / 0.5);
  std::vector<ArmHypothesis> kept;
  for (int h = 0; h < kNumArmHypotheses; ++h) {
    if (ArmHypothesis(h) == f.most_likely() || f.weights()[std::size_t(h)] >= o.min_weight)
      kept.push_back(ArmHypothesis(h));
  }
  const ocp::ArmOccupancy occ = f.Occupancy();
  const auto links = f.Links(f.Predict(ArmHypothesis::kStill, 0.0));
  int moves_bound = 0;
  for (int k = 0; k < occ.step_count(); ++k) {
    const double tau = k * occ.dt_s();
    for (int j = 0; j < occ.capsule_count(); ++j) {
      const ArmHypothesis h = kept[std::size_t(j / ArmForecast::kLinkCapsules)];
      const double margin = occ.step(k)[std::size_t(j)].radius_m -
                            links[std::size_t(j % ArmForecast::kLinkCapsules)].radius_m;
      const double rule_m =
          std::min({o.max_spread_m, o.max_spread_rate_m_per_s * tau, f.Error(h, tau)});
      const double moves_m = std::min(L, v * tau);
      EXPECT_NEAR(margin, std::max(rule_m, moves_m), 1e-12) << "step " << k;
      moves_bound += tau > 0.0 && moves_m > rule_m;
    }
  }
  EXPECT_EQ(moves_bound, (occ.step_count() - 1) * occ.capsule_count());
}

// Early in a rest the clock expects to go on (at 12.0 s, 0.3 s into a
// rest expected to last the shortest of its last six, 0.9 s), the error
// of a hypothesis is its covered error: predictions made at rest that fell
// due within a rest's expected end, pooled over horizons. The still
// hypothesis's is near nothing (its misses are the moves, which covered
// predictions do not see), the same at every tau in the remainder; past
// the remainder it is the horizon error, centimetres, of predictions a
// move spoiled. (Its rests are short: about two covered predictions
// each, so four are enough here.)
TEST(ArmForecast, WithinARestTheErrorIsTheCoveredError) {
  ArmForecastOptions o;
  o.min_covered_samples = 4;
  const ArmForecast f = Fed(RestsAndSwings, 12.0, {}, o);
  const double r = f.rest_remaining_s();
  ASSERT_GT(r, 0.4);
  const double e_near = f.Error(ArmHypothesis::kStill, 0.1);
  EXPECT_LT(e_near, 0.002);
  EXPECT_EQ(f.Error(ArmHypothesis::kStill, 0.35), e_near);
  EXPECT_GT(f.Error(ArmHypothesis::kStill, r + 0.5), 0.02);
}

// The moves kept are those between rests with the gripper over the table
// (its rim and rest_region_margin_m beyond): RestsAndSwings rests with its
// gripper from the table's axis at the distances below, so a margin past
// the farthest keeps its moves and one short of the nearest keeps none.
TEST(ArmForecast, TheRestsMovesAreKeptOnlyOverTheTable) {
  const ArmForecast probe(kModel, Team::kRed);
  const Eigen::Vector3d axis_B = X_WBase(Team::kRed).inverse() * Eigen::Vector3d::Zero();
  double nearest_m = 1e9, farthest_m = 0.0;
  for (const double t : {0.5, 2.0}) {  // the rests' two spots (out and back)
    const double d = (probe.ScoredPoints(RestsAndSwings(t).q)[2] - axis_B).head<2>().norm();
    nearest_m = std::min(nearest_m, d);
    farthest_m = std::max(farthest_m, d);
  }
  ASSERT_GT(nearest_m, course::kTurntableRadiusM + 0.02);
  ArmForecastOptions o;
  o.rest_region_margin_m = farthest_m - course::kTurntableRadiusM + 0.01;
  EXPECT_GT(Fed(RestsAndSwings, 12.7, {}, o).rest_clock().longest_move_m(), 0.1);
  o.rest_region_margin_m = nearest_m - course::kTurntableRadiusM - 0.01;
  const ArmForecast off = Fed(RestsAndSwings, 12.7, {}, o);
  EXPECT_EQ(off.rest_clock().longest_move_m(), 0.0);
  EXPECT_EQ(off.rest_clock().rest_lengths_s().size(), 6u);  // its rests still counted
}

// Running on at a constant velocity and then stopping: the braking
// hypothesis predicts the stop, within the limits.
TEST(ArmForecast, BrakingStopsWithinTheDeceleration) {
  ArmForecastOptions o;
  ArmForecast f(kModel, Team::kRed, o);
  ArmState s;
  s.q = Pose();
  s.qd << 0.8, 0.0, -0.4, 0.0, 0.0;
  f.Update(0.0, s, {});
  const JointVector stop = f.Predict(ArmHypothesis::kBrake, 5.0);
  // v^2 / (2 a) along each joint's velocity.
  EXPECT_NEAR(stop[0] - s.q[0], 0.8 * 0.8 / (2 * o.brake_rad_per_s2), 1e-12);
  EXPECT_NEAR(stop[2] - s.q[2], -0.4 * 0.4 / (2 * o.brake_rad_per_s2), 1e-12);
  EXPECT_EQ(f.Predict(ArmHypothesis::kBrake, 5.0), f.Predict(ArmHypothesis::kBrake, 1.0));
  EXPECT_EQ(f.Predict(ArmHypothesis::kStill, 1.0), s.q);
}

// A sine of each period in the search range: the period is fitted within
// 1 %, the periodic hypothesis weighs most, and its prediction 2 s ahead
// is within 5 mm.
TEST(ArmForecast, ThePeriodicHypothesisRecoversASinesPeriod) {
  for (const double period : {1.0, 2.5, 4.0, 6.0}) {
    SCOPED_TRACE(period);
    const auto at = [period](double t) {
      ArmState s;
      const double w = 2 * M_PI / period;
      s.q = Pose();
      s.q[0] += 0.4 * std::sin(w * t);
      s.q[2] += 0.2 * std::sin(w * t + 1.0);
      s.qd[0] = 0.4 * w * std::cos(w * t);
      s.qd[2] = 0.2 * w * std::cos(w * t + 1.0);
      return s;
    };
    const double t_end = 11.0;
    const ArmForecast f = Fed(at, t_end);
    EXPECT_NEAR(f.period_s(), period, 0.01 * period);
    EXPECT_EQ(f.most_likely(), ArmHypothesis::kPeriodic);
    const auto predicted = f.ScoredPoints(f.Predict(ArmHypothesis::kPeriodic, 2.0));
    const auto actual = f.ScoredPoints(at(t_end + 2.0).q);
    for (std::size_t j = 0; j < 3; ++j) EXPECT_LT((predicted[j] - actual[j]).norm(), 0.005);
  }
}

// Heading for a goal: of two candidates, the one its velocity points at;
// the prediction ends there, gripper down over it.
TEST(ArmForecast, TheGoalHypothesisHeadsForTheGoalItsVelocityPointsAt) {
  const Eigen::Isometry3d X_RB = X_WBase(Team::kRed).inverse() * X_WBase(Team::kBlue);
  // Two blocks by blue's base (red's base frame), and a start between them.
  const Eigen::Vector3d left = X_RB * Eigen::Vector3d(0.22, 0.08, 0.03),
                        right = X_RB * Eigen::Vector3d(0.22, -0.08, 0.03);
  ArmState s;
  s.q << 0.0, 0.2, -0.4, 0.2, 0.0;
  s.qd << 0.5, 0.0, 0.0, 0.0, 0.0;  // turning towards +y of blue's base
  ArmForecast f(kModel, Team::kRed);
  f.Update(0.0, s, {right, left});
  const JointVector q_end = f.Predict(ArmHypothesis::kGoal, 10.0);
  const Eigen::Vector3d p = X_RB * EndEffectorPose(kModel, q_end).translation();
  EXPECT_LT((p - (left + Eigen::Vector3d(0, 0, 0.03))).norm(), 1e-6);
  // No faster than its velocity limits.
  const JointVector q_01 = f.Predict(ArmHypothesis::kGoal, 0.1);
  EXPECT_TRUE(((q_01 - s.q).cwiseAbs() - 0.1 * kModel.velocity_limits()).maxCoeff() <= 1e-12);
}

TEST(ArmForecast, EarliestReachIsAtTheVelocityLimits) {
  ArmForecast f(kModel, Team::kRed);
  ArmState s;
  s.q = Pose();
  f.Update(0.0, s, {});
  const Eigen::Vector3d gripper = X_WBase(Team::kRed).inverse() * X_WBase(Team::kBlue) *
                                  EndEffectorPose(kModel, s.q).translation();
  EXPECT_TRUE(std::isinf(f.EarliestReachS(Eigen::Vector3d(5.0, 5.0, 0.0))));
  EXPECT_GE(f.EarliestReachS(gripper + Eigen::Vector3d(0, 0, 0.05)), 0.0);
  EXPECT_GT(f.EarliestReachS(Eigen::Vector3d(0.2, 0.2, 0.06)), 0.1);
}

TEST(ArmForecast, RefusesOptionsThatAreNotValid) {
  ArmForecastOptions o;
  o.max_period_s = 9.0;  // with a 3 s window, more than the 11 s of history
  EXPECT_THROW(ArmForecast(kModel, Team::kRed, o), std::invalid_argument);
  EXPECT_NO_THROW(ArmForecast(kModel, Team::kRed));
  // The rest's options, each named in the reason.
  const std::vector<std::pair<std::string, void (*)(ArmForecastOptions*)>> bad = {
      {"rest_score_window_s", [](ArmForecastOptions* b) { b->rest_score_window_s = 0.0; }},
      {"rest_region_margin_m", [](ArmForecastOptions* b) { b->rest_region_margin_m = -0.01; }},
      {"min_covered_samples", [](ArmForecastOptions* b) { b->min_covered_samples = 0; }},
      {"min_rests", [](ArmForecastOptions* b) { b->rest.min_rests = 0; }},
  };
  for (const auto& [field, spoil] : bad) {
    ArmForecastOptions b;
    spoil(&b);
    std::string why;
    EXPECT_FALSE(b.IsValid(&why)) << field;
    EXPECT_NE(why.find(field), std::string::npos) << why;
  }
}

TEST(ArmForecast, SkipsStatesNotFiniteAndTimesNotIncreasing) {
  ArmForecast f(kModel, Team::kRed);
  ArmState s;
  s.q = Pose();
  f.Update(0.0, s, {});
  ArmState bad = s;
  bad.q[1] = std::nan("");
  f.Update(0.02, bad, {});
  f.Update(-1.0, s, {});
  EXPECT_EQ(f.t_s(), 0.0);
  EXPECT_TRUE(f.Occupancy().IsValid(nullptr));
}

// The hoverer (recorded, seed 1, camera: red optimal) rests at a spot up
// to its 2.5 s dwell, then jumps to the next. Its rests are recovered
// (none longer than the dwell); where the forecast expects one to go on (a
// remainder r), the arm is still at t + r (within the clock's leave_m) in
// most ticks (127 of 154 here: the misses are its bobs, 2.5 cm every 0.6
// s at some spots, which its shortest rests do not yet show); and at the
// first tick past that at which its palm has left the still capsules'
// reach, the palm is inside the occupancy (127 of 127; 54 without the
// rest's margin).
TEST(ArmForecast, TheHoverersRestsAreForecastAndWhereItGoesAfterIsCovered) {
  match::MatchOptions options;
  options.seed = 1;
  options.red = PolicyKind::kOptimal;
  options.blue = PolicyKind::kHoverer;
  const std::vector<ForecastTick> ticks = match::RecordOtherArm(options, Team::kRed);
  const ArmForecastOptions o;
  ArmForecast f(kModel, Team::kRed, o);
  // A palm 7 cm or more from where it rests is beyond the reach of the
  // still hypothesis's palm capsule (its spread is at most max_spread_m
  // 5 cm, the palm's radius 1.2 cm). Other capsules may still cover it:
  // 54 of these ticks are covered without the rest's margin.
  const double left_m = o.max_spread_m + o.palm_radius_m + 0.008;
  int claims = 0, held = 0, left = 0, covered = 0;
  for (std::size_t i = 0; i < ticks.size(); ++i) {
    const ForecastTick& t = ticks[i];
    f.Update(t.t_s, t.other, t.goals_B, t.own_gripper_B);
    const double r = f.rest_remaining_s();
    if (r < 0.2 || i % 5 != 0) continue;
    const std::size_t j = i + std::size_t(std::lround(r / kControlPeriodS));
    if (j >= ticks.size()) continue;
    const auto now = f.ScoredPoints(t.other.q), then = f.ScoredPoints(ticks[j].other.q);
    double moved_m = 0.0;
    for (std::size_t p = 0; p < 3; ++p) moved_m = std::max(moved_m, (now[p] - then[p]).norm());
    ++claims;
    held += moved_m < o.rest.leave_m;
    // The first tick past the expected end (within the horizon) that the
    // palm has left.
    const Eigen::Vector3d palm_now = f.Links(t.other.q, t.other.gripper_mm)[2].b;
    for (std::size_t k = j; k < ticks.size() && ticks[k].t_s - t.t_s <= o.horizon_s; ++k) {
      const Eigen::Vector3d palm = f.Links(ticks[k].other.q, ticks[k].other.gripper_mm)[2].b;
      if ((palm - palm_now).norm() < left_m) continue;
      const ocp::ArmOccupancy occ = f.Occupancy();
      bool in = false;
      for (int c = 0; c < occ.capsule_count() && !in; ++c)
        in = ocp::CapsuleDistance(occ.At(c, ticks[k].t_s), {}, palm) <= 0.0;
      ++left;
      covered += in;
      break;
    }
  }
  for (const double l : f.rest_clock().rest_lengths_s()) EXPECT_LE(l, 2.5 + 2 * kControlPeriodS);
  EXPECT_GT(claims, 50);
  EXPECT_GE(held, 0.75 * claims);
  EXPECT_GT(left, 0.3 * claims);
  EXPECT_GE(covered, 0.95 * left);
}

// Recorded matches, red optimal against each opponent, seed 1 (60 s,
// camera sensing): the forecast's median and 90th-percentile errors (the
// largest of elbow, wrist and gripper) at 0.5, 1 and 2 s under bounds set
// about twice what seeds 1-3 measured (docs/BENCHMARKS.md gives seeds over
// a range), never worse than holding still by more than 15 mm at the
// median; the periodic opponents' periods within 5 %; the rammer, and it
// only, believed a chaser.
struct Bound {
  double median_mm[3], p90_mm[3];
  double period_s;  // 0: none expected
};

TEST(ArmForecast, ErrorAgainstHorizonOnRecordedOpponents) {
  const std::map<std::string, Bound> bounds = {
      {"parker", {{1, 1, 1}, {1, 1, 1}, 0.0}},
      {"sweeper", {{5, 5, 5}, {120, 250, 450}, 4.0}},
      {"swinger", {{5, 5, 5}, {60, 100, 160}, 6.0}},
      {"hoverer", {{10, 45, 160}, {150, 180, 200}, 0.0}},
      {"rammer", {{30, 45, 60}, {120, 160, 200}, 0.0}},
      {"seed", {{30, 60, 150}, {250, 440, 690}, 0.0}},
      {"optimal", {{5, 5, 5}, {300, 550, 700}, 0.0}},
  };
  for (const auto& [name, b] : bounds) {
    SCOPED_TRACE(name);
    match::MatchOptions options;
    options.seed = 1;
    options.red = PolicyKind::kOptimal;
    ASSERT_TRUE(ParsePolicyKind(name, &options.blue));
    const std::vector<ForecastTick> ticks = match::RecordOtherArm(options, Team::kRed);
    const std::vector<HorizonErrors> e = EvaluateForecast(kModel, Team::kRed, ticks);
    ASSERT_EQ(e.size(), 3u);
    for (int k = 0; k < 3; ++k) {
      ASSERT_GT(e[std::size_t(k)].forecast_m.size(), 500u);
      const double median = 1e3 * Quantile(e[std::size_t(k)].forecast_m, 0.5);
      const double p90 = 1e3 * Quantile(e[std::size_t(k)].forecast_m, 0.9);
      EXPECT_LE(median, b.median_mm[k]) << "at " << e[std::size_t(k)].horizon_s << " s";
      EXPECT_LE(p90, b.p90_mm[k]) << "at " << e[std::size_t(k)].horizon_s << " s";
      EXPECT_LE(median, 1e3 * Quantile(e[std::size_t(k)].still_m, 0.5) + 15.0);
    }
    ArmForecast f(kModel, Team::kRed);
    std::size_t chased = 0;
    for (const ForecastTick& t : ticks) {
      f.Update(t.t_s, t.other, t.goals_B, t.own_gripper_B);
      chased += f.pursuit_usable();
    }
    // The rammer is believed a chaser most of the match; nothing else ever.
    if (name == "rammer") {
      EXPECT_GT(chased, ticks.size() / 2);
    } else {
      EXPECT_EQ(chased, 0u);
    }
    if (b.period_s > 0) {
      EXPECT_NEAR(f.period_s(), b.period_s, 0.05 * b.period_s);
    }
  }
}

}  // namespace
}  // namespace lynxstack::control
