// The other arm's visits to the turntable, timed: on a synthetic square
// wave of visits, and on the seed policy's arm in a recorded match.

#include "lynxstack/control/belief/table_visits.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "lynxstack/core/arm_io.h"
#include "lynxstack/core/course_world.h"
#include "lynxstack/core/forward_kinematics.h"
#include "lynxstack/match/other_arm_record.h"

namespace lynxstack::control {
namespace {

const Eigen::Vector3d kOver(0.02, -0.03, 0.10);  // above the table
const Eigen::Vector3d kAway(0.0, -0.40, 0.10);   // over a static plate

// Visits of 1.5 s, away 3 s, from t = 0.5 s (it starts away); within each
// visit a 0.2 s swing past the rim and back.
Eigen::Vector3d SquareWave(double t) {
  if (t < 0.5) return kAway;
  const double phase = std::fmod(t - 0.5, 4.5);
  if (phase >= 0.6 && phase < 0.8) return Eigen::Vector3d(0.0, -0.16, 0.1);
  return phase < 1.5 ? kOver : kAway;
}

TEST(TableVisits, TimesTheGapsBetweenVisitsAndPredictsTheReturn) {
  TableVisits v;
  const double inf = std::numeric_limits<double>::infinity();
  for (int k = 0; k * kControlPeriodS <= 20.0 + 1e-9; ++k) {
    const double t = k * kControlPeriodS;
    v.Update(t, SquareWave(t));
    const double phase = std::fmod(t - 0.5, 4.5);
    if (t >= 0.5 && phase < 1.5) {
      // Over it (the swing is part of the visit): expected to leave at
      // 1.5 s into it, once a visit has been timed; before, at the prior's
      // 2 s.
      const double visit_s = t < 4.5 + 0.5 ? TableVisitOptions{}.prior_visit_s : 1.5;
      EXPECT_NEAR(v.time_to_leave_s(t), visit_s - phase, 1e-9) << "t " << t;
    }
    if (t < 0.5 || phase < 1.5 + 0.3) {
      // Over the table, or just left: nothing to wait for. Away before it
      // has come back once: unknown.
      EXPECT_EQ(v.time_to_return_s(t), t < 0.5 ? inf : 0.0) << "t " << t;
      continue;
    }
    EXPECT_EQ(v.time_to_leave_s(t), -inf) << "t " << t;
    if (t < 4.5 + 0.5) {
      EXPECT_EQ(v.time_to_return_s(t), inf) << "t " << t;
      continue;
    }
    // Left at 1.5 into the cycle: back at 4.5, 3 s later (within a tick).
    EXPECT_NEAR(v.time_to_return_s(t), 4.5 - phase, kControlPeriodS + 1e-9) << "t " << t;
  }
  ASSERT_EQ(v.gaps_s().size(), 3u);  // the last three of four, no swing among them
  for (const double g : v.gaps_s()) EXPECT_NEAR(g, 3.0, kControlPeriodS + 1e-9);
  ASSERT_EQ(v.visits_s().size(), 3u);
  for (const double l : v.visits_s()) EXPECT_NEAR(l, 1.5, kControlPeriodS + 1e-9);
  // Late: it may come at any moment, never a negative wait.
  for (int k = 0; k < 100; ++k) v.Update(20.0 + 1.5 + k * kControlPeriodS, kAway);
  EXPECT_EQ(v.time_to_return_s(20.0 + 1.5 + 100 * kControlPeriodS), 0.0);
}

TEST(TableVisits, SkipsPositionsNotFinite) {
  TableVisits v;
  v.Update(0.0, kOver);
  v.Update(0.02, Eigen::Vector3d(std::nan(""), 0.0, 0.0));
  EXPECT_TRUE(v.over_table(0.02));
  v.Update(0.04, kAway);
  EXPECT_TRUE(v.over_table(0.04));  // (less than min_away_s away)
  EXPECT_FALSE(v.over_table(0.5));
}

// The seed policy's arm (blue) in recorded matches against the optimal
// policy, seeds 1 to 3: a window the policy takes (the arm expected away
// for window_min_s, 1 s, or more) is one: the arm stays away that long in
// at least 90 % of the ticks that claim it; and its visits last 1 to 3 s
// (over the table, descending, waiting for a block, lifting).
TEST(TableVisits, TheSeedPolicysWindowsAreWindows) {
  const LynxModel model = LynxModel::Al5d();
  int claims = 0, held = 0;
  for (const unsigned seed : {1u, 2u, 3u}) {
    match::MatchOptions options;
    options.seed = seed;
    options.red = PolicyKind::kOptimal;
    options.blue = PolicyKind::kSeed;
    const std::vector<ForecastTick> ticks = match::RecordOtherArm(options, Team::kRed);
    std::vector<Eigen::Vector3d> g_W;
    for (const ForecastTick& t : ticks) {
      g_W.push_back(X_WBase(Team::kBlue) * EndEffectorPose(model, t.other.q).translation());
    }
    TableVisits v;
    for (std::size_t i = 0; i < ticks.size(); ++i) {
      v.Update(ticks[i].t_s, g_W[i]);
      if (v.time_to_return_s(ticks[i].t_s) < 1.0 || v.gaps_s().empty()) continue;
      bool away = true;
      for (std::size_t j = i; j < ticks.size() && ticks[j].t_s <= ticks[i].t_s + 1.0; ++j) {
        away = away && g_W[j].head<2>().norm() >=
                           course::kTurntableRadiusM + TableVisitOptions{}.over_margin_m;
      }
      ++claims;
      held += away;
    }
    ASSERT_GE(v.visits_s().size(), 2u) << "seed " << seed;
    for (const double l : v.visits_s()) {
      EXPECT_GT(l, 1.0) << "seed " << seed;
      EXPECT_LT(l, 3.0) << "seed " << seed;
    }
  }
  std::printf("%d of %d ticks claiming a window of 1 s had one\n", held, claims);
  EXPECT_GT(claims, 100);
  EXPECT_GE(held, 0.9 * claims);
}

}  // namespace
}  // namespace lynxstack::control
