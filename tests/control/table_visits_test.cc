// The other arm's visits to the turntable, timed: on a synthetic schedule
// of visits and times away, and on the seed policy's arm in recorded
// matches.

#include "lynxstack/control/belief/table_visits.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "lynxstack/control/policies/optimal_options.h"
#include "lynxstack/core/arm_io.h"
#include "lynxstack/core/course_world.h"
#include "lynxstack/core/forward_kinematics.h"
#include "lynxstack/match/other_arm_record.h"

namespace lynxstack::control {
namespace {

const Eigen::Vector3d kOver(0.02, -0.03, 0.10);  // above the table
const Eigen::Vector3d kAway(0.0, -0.40, 0.10);   // over a static plate
const Eigen::Vector3d kSwing(0.0, -0.16, 0.10);  // just past the rim
constexpr double kPeriodS = kControlPeriodS;     // the ticks of the schedules

// The median of the last three (of two, the longer), as the header says.
double MedianOfLastThree(std::vector<double> v) {
  if (v.size() > 3) v.erase(v.begin(), v.end() - 3);
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// Visits and times away of differing lengths (in ticks), from t = 0 (it
// starts away); within each visit, 10 ticks in, a swing past the rim of
// 14 ticks (0.28 s: less than min_away_s, part of the visit). Every claim
// against the lengths the schedule itself gives, at every tick.
TEST(TableVisits, TimesVisitsAndTimesAwayAndPredictsFromTheirMedians) {
  const std::vector<int> away = {40, 150, 100, 200, 120, 90};
  const std::vector<int> visit = {75, 50, 100, 60, 80, 70};
  TableVisits v;
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> gaps, visits;  // those ended, from the schedule
  int k = 0;
  for (std::size_t i = 0; i < away.size(); ++i) {
    const int left_tick = k;
    for (int j = 0; j < away[i]; ++j, ++k) {
      const double t = k * kPeriodS;
      v.Update(t, kAway);
      if (i == 0) {
        EXPECT_EQ(v.time_to_return_s(t), inf) << "never over the table, t " << t;
        continue;
      }
      if (j < 15) continue;  // (still part of the visit: within min_away_s)
      EXPECT_EQ(v.time_to_leave_s(t), -inf) << "t " << t;
      const double expected =
          gaps.empty() ? inf : std::max(0.0, MedianOfLastThree(gaps) - (k - left_tick) * kPeriodS);
      if (std::isinf(expected)) {
        EXPECT_EQ(v.time_to_return_s(t), inf) << "t " << t;
      } else {
        EXPECT_NEAR(v.time_to_return_s(t), expected, 1e-9) << "t " << t;
      }
    }
    if (i > 0) gaps.push_back((k - left_tick) * kPeriodS);
    const int came_tick = k;
    int last_left_tick = k;
    for (int j = 0; j < visit[i]; ++j, ++k) {
      const double t = k * kPeriodS;
      const bool swing = j >= 10 && j < 24;
      if (swing && j == 10) last_left_tick = k;
      v.Update(t, swing ? kSwing : kOver);
      EXPECT_TRUE(v.over_table(t)) << "t " << t;
      EXPECT_EQ(v.time_to_return_s(t), 0.0) << "t " << t;
      const double visit_s =
          visits.empty() ? TableVisitOptions{}.prior_visit_s : MedianOfLastThree(visits);
      EXPECT_NEAR(v.time_to_leave_s(t), visit_s - (k - came_tick) * kPeriodS, 1e-9) << "t " << t;
    }
    (void)last_left_tick;
    visits.push_back(visit[i] * kPeriodS);
  }
  // The last three of each, in order.
  ASSERT_EQ(v.gaps_s().size(), 3u);
  ASSERT_EQ(v.visits_s().size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(v.gaps_s()[i], away[away.size() - 3 + i] * kPeriodS, 1e-9);
    EXPECT_NEAR(v.visits_s()[i], visit[visit.size() - 4 + i] * kPeriodS, 1e-9);
  }
  // Late: it may come at any moment, never a negative wait.
  for (int j = 0; j < 400; ++j, ++k) v.Update(k * kPeriodS, kAway);
  EXPECT_EQ(v.time_to_return_s((k - 1) * kPeriodS), 0.0);
}

// A time away of exactly min_away_s (15 ticks) is one: it ends the visit
// and is timed; 14 ticks are a swing.
TEST(TableVisits, ATimeAwayOfMinAwayIsOneASwingIsNot) {
  for (const int ticks : {14, 15}) {
    TableVisits v;
    int k = 0;
    for (; k < 50; ++k) v.Update(k * kPeriodS, kOver);
    for (int j = 0; j < ticks; ++j, ++k) v.Update(k * kPeriodS, kAway);
    for (int j = 0; j < 10; ++j, ++k) v.Update(k * kPeriodS, kOver);
    EXPECT_EQ(v.gaps_s().size(), ticks == 15 ? 1u : 0u) << ticks;
    EXPECT_EQ(v.visits_s().size(), ticks == 15 ? 1u : 0u) << ticks;
    if (ticks == 15) {
      EXPECT_NEAR(v.gaps_s()[0], 15 * kPeriodS, 1e-9);
      EXPECT_NEAR(v.visits_s()[0], 50 * kPeriodS, 1e-9);
    }
  }
}

TEST(TableVisits, SkipsWhatIsNotFiniteAndTimesNotIncreasing) {
  TableVisits v;
  v.Update(0.0, kOver);
  v.Update(0.02, kOver);
  v.Update(0.04, Eigen::Vector3d(std::nan(""), 0.0, 0.0));  // skipped
  v.Update(0.04, kAway);                                    // left at 0.04
  v.Update(0.02, kOver);                                    // skipped: back in time
  v.Update(std::nan(""), kOver);                            // skipped
  EXPECT_TRUE(v.over_table(0.33));                          // (less than min_away_s after leaving)
  EXPECT_FALSE(v.over_table(0.35));
}

// The seed policy's arm (blue) in recorded matches against the optimal
// policy, seeds 1 to 3: a window the policy takes (the arm away and not
// expected back within window_min_s, 1 s) is one: the arm stays away that
// long in at least 90 % of the ticks that claim it; and its visits last 1
// to 3 s (over the table, descending, waiting for a block, lifting). Its
// first time away, not yet timed, is taken as a window too: those ticks
// are counted apart.
TEST(TableVisits, TheSeedPolicysWindowsAreWindows) {
  const LynxModel model = LynxModel::Al5d();
  const double window_s = OptimalPolicyOptions{}.window_min_s;
  int claims = 0, held = 0, first_claims = 0, first_held = 0;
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
      if (v.time_to_return_s(ticks[i].t_s) < window_s) continue;
      bool away = true;
      for (std::size_t j = i; j < ticks.size() && ticks[j].t_s <= ticks[i].t_s + window_s; ++j) {
        away = away && g_W[j].head<2>().norm() >=
                           course::kTurntableRadiusM + TableVisitOptions{}.over_margin_m;
      }
      if (v.gaps_s().empty()) {
        ++first_claims;
        first_held += away;
      } else {
        ++claims;
        held += away;
      }
    }
    ASSERT_GE(v.visits_s().size(), 2u) << "seed " << seed;
    for (const double l : v.visits_s()) {
      EXPECT_GT(l, 1.0) << "seed " << seed;
      EXPECT_LT(l, 3.0) << "seed " << seed;
    }
  }
  std::printf("%d of %d ticks claiming a timed window of 1 s had one; %d of %d of a first\n", held,
              claims, first_held, first_claims);
  EXPECT_GT(claims, 100);
  EXPECT_GE(held, 0.9 * claims);
  // A first time away is a bet (its length unknown), not a forecast: of
  // these ticks 162 of 348 had 1 s left (measured; no bound).
  EXPECT_GT(first_claims, 50);
}

}  // namespace
}  // namespace lynxstack::control
