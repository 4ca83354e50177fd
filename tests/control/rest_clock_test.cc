// The rest clock on synthetic motion: rests of known lengths, a creep
// within the hysteresis, pauses too short to count, an arm that never
// rests.

#include "lynxstack/control/belief/rest_clock.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <vector>

#include "lynxstack/core/arm_io.h"

namespace lynxstack::control {
namespace {

// The three scored points, all at x(t) along the x axis.
RestClock::Points At(double x) {
  RestClock::Points p;
  for (int j = 0; j < 3; ++j) p[std::size_t(j)] = Eigen::Vector3d(x, 0.1 * j, 0.0);
  return p;
}

// Feeds the clock x(t) at the control period over [t0, t_end].
template <typename F>
void Feed(RestClock* clock, F x, double t0, double t_end) {
  for (int k = int(std::lround(t0 / kControlPeriodS)); k * kControlPeriodS <= t_end + 1e-9; ++k)
    clock->Update(k * kControlPeriodS, At(x(k * kControlPeriodS)));
}

// Rests of the given lengths, each followed by a 0.4 s move of 10 cm
// (out and back by turns).
struct Cycle {
  std::vector<double> rests_s;
  double move_s = 0.4;
  double RestStart(std::size_t i) const {
    double t = 0.0;
    for (std::size_t j = 0; j < i; ++j) t += rests_s[j] + move_s;
    return t;
  }
  double X(double t) const {
    for (std::size_t i = 0; i < rests_s.size(); ++i) {
      const double s = RestStart(i), x = i % 2 == 0 ? 0.0 : 0.1;
      if (t < s + rests_s[i]) return x;
      if (t < s + rests_s[i] + move_s)
        return x + (i % 2 == 0 ? 0.1 : -0.1) * (t - s - rests_s[i]) / move_s;
    }
    return rests_s.size() % 2 == 0 ? 0.0 : 0.1;
  }
};

TEST(RestClock, ExpectsTheShortestOfTheLastRests) {
  Cycle c;
  c.rests_s = {2.0, 1.6, 2.2, 1.9, 2.4, 2.1};
  const RestClockOptions o;
  RestClock clock(o);
  const auto x = [&c](double t) { return c.X(t); };
  // Before min_rests rests: nothing claimed.
  Feed(&clock, x, 0.0, c.RestStart(2) + 0.5);
  ASSERT_TRUE(clock.resting());
  EXPECT_TRUE(std::isinf(clock.expected_end_s()));
  Feed(&clock, x, c.RestStart(2) + 0.5 + kControlPeriodS, c.RestStart(3) + 0.5);
  ASSERT_TRUE(clock.resting());
  ASSERT_EQ(clock.rest_lengths_s().size(), 3u);
  // A rest starts when the move ends (the probe's look back) and ends once
  // the move has gone leave_m (a tenth of it, 0.04 s): each recovered
  // within two ticks.
  EXPECT_NEAR(clock.rest_start_s(), c.RestStart(3), kControlPeriodS + 1e-9);
  for (std::size_t i = 0; i < 3; ++i)
    EXPECT_NEAR(clock.rest_lengths_s()[i], c.rests_s[i], 2 * kControlPeriodS + 1e-9);
  // The fourth rest is expected to end at its start plus the shortest.
  EXPECT_NEAR(clock.expected_end_s(), c.RestStart(3) + 1.6, 3 * kControlPeriodS + 1e-9);
  // Moving: nothing expected.
  Feed(&clock, x, c.RestStart(3) + 0.5 + kControlPeriodS, c.RestStart(4) - 0.1);
  EXPECT_FALSE(clock.resting());
  EXPECT_TRUE(std::isinf(clock.expected_end_s()) && clock.expected_end_s() < 0);
}

// A creep of 8 mm over a rest (under leave_m) does not end it; a step of
// 3 cm does.
TEST(RestClock, ARestEndsOnlyWhenTheArmLeavesWhereItStarted) {
  RestClock clock;
  Feed(
      &clock, [](double t) { return 0.008 * std::min(t / 3.0, 1.0); }, 0.0, 3.0);
  EXPECT_TRUE(clock.resting());
  EXPECT_NEAR(clock.rest_start_s(), 0.0, 1e-9);
  Feed(
      &clock, [](double) { return 0.03; }, 3.0 + kControlPeriodS, 3.1);
  EXPECT_FALSE(clock.resting());
  ASSERT_EQ(clock.rest_lengths_s().size(), 1u);
  EXPECT_NEAR(clock.rest_lengths_s()[0], 3.0 + kControlPeriodS, 1e-9);
}

// Pauses of 0.22 s between 10 cm moves: each is seen as a rest (0.2 s
// within motion_m) and ends 0.26 s after it began (the move has gone
// leave_m 0.04 s in), under min_rest_s: none counted, nothing expected.
// With min_rest_s 0 the same pauses are counted.
TEST(RestClock, PausesShorterThanARestAreNotCounted) {
  Cycle c;
  c.rests_s = std::vector<double>(8, 0.22);
  for (const double min_rest_s : {0.3, 0.0}) {
    SCOPED_TRACE(min_rest_s);
    RestClockOptions o;
    o.min_rest_s = min_rest_s;
    RestClock clock(o);
    int resting_ticks = 0;
    for (int k = 0; k * kControlPeriodS <= c.RestStart(7); ++k) {
      clock.Update(k * kControlPeriodS, At(c.X(k * kControlPeriodS)));
      resting_ticks += clock.resting();
    }
    EXPECT_GE(resting_ticks, 7);  // each pause seen
    if (min_rest_s > 0.0) {
      EXPECT_TRUE(clock.rest_lengths_s().empty());
      EXPECT_TRUE(std::isinf(clock.expected_end_s()));
    } else {
      EXPECT_GE(clock.rest_lengths_s().size(), 6u);
      for (const double l : clock.rest_lengths_s()) EXPECT_LT(l, 0.3);
    }
  }
}

// An arm creeping at 2 cm/s for 4 s after a rest: it goes leave_m from
// where its rest started in 0.5 s, but never a whole probe beyond
// motion_m, so each new rest's probe looks back into the last one. It is
// one rest going on, and no move is kept (counted as a move, the creep's
// leave_m over the time between the rests, negative and clamped to 1 ms,
// read about 10 m/s).
TEST(RestClock, ACreepPastTheHysteresisIsOneRestGoingOn) {
  RestClock clock;
  const auto x = [](double t) { return t < 1.0 ? 0.0 : 0.02 * (t - 1.0); };
  int rests_started = 0;
  bool was_resting = false;
  for (int k = 0; k * kControlPeriodS <= 5.0 + 1e-9; ++k) {
    clock.Update(k * kControlPeriodS, At(x(k * kControlPeriodS)));
    rests_started += clock.resting() && !was_resting;
    was_resting = clock.resting();
  }
  EXPECT_GE(rests_started, 5);  // the creep ends it, and it goes on
  EXPECT_NEAR(clock.rest_start_s(), 0.0, 1e-9);
  EXPECT_TRUE(clock.rest_lengths_s().empty());
  EXPECT_EQ(clock.longest_move_m(), 0.0);
  EXPECT_EQ(clock.fastest_move_m_per_s(), 0.0);
  // It moves off at 0.5 m/s: the one rest, of about 5 s, is counted.
  Feed(
      &clock, [](double t) { return 0.08 + 0.5 * (t - 5.0); }, 5.0 + kControlPeriodS, 5.2);
  ASSERT_EQ(clock.rest_lengths_s().size(), 1u);
  EXPECT_NEAR(clock.rest_lengths_s()[0], 5.0, 0.1);
}

// After a counted rest that crept 8 cm, a step of 2 cm into the next
// rest: the move kept starts where the creep was last anchored (within
// leave_m and the probe's creep of its end), not where the rest began.
TEST(RestClock, AMoveAfterACreepStartsWhereTheCreepEnded) {
  RestClock clock;
  const auto x = [](double t) {
    if (t < 1.0) return 0.0;
    if (t < 5.0) return 0.02 * (t - 1.0);        // creeping to 8 cm
    if (t < 5.1) return 0.08 + 0.2 * (t - 5.0);  // a step of 2 cm
    return 0.10;
  };
  Feed(&clock, x, 0.0, 7.0);
  ASSERT_TRUE(clock.resting());
  ASSERT_EQ(clock.rest_lengths_s().size(), 1u);
  EXPECT_GE(clock.longest_move_m(), 0.02 - 1e-9);
  EXPECT_LE(clock.longest_move_m(), 0.02 + 0.01 + 0.004 + 1e-9);
}

// A 10 cm move at 0.25 m/s with a 0.21 s pause halfway, between rests
// of 1 s. The pause is seen as a rest (within motion_m for the pause and
// the 0.02 s it takes to go 5 mm: 0.23 s), lasts 0.27 s (with the 0.04 s
// to go leave_m), and is not counted: the move kept is the whole 10 cm,
// at its speed over the time between the rests.
TEST(RestClock, APauseDoesNotSplitAMove) {
  const double rest_s = 1.0, half_s = 0.2, pause_s = 0.21;
  const double cycle_s = rest_s + 2 * half_s + pause_s;
  // x over one cycle, out (even cycles) and back (odd).
  const auto x = [&](double t) {
    const int i = int(t / cycle_s);
    const double u = t - i * cycle_s, from = i % 2 == 0 ? 0.0 : 0.1;
    const double sign = i % 2 == 0 ? 1.0 : -1.0;
    double gone = 0.0;
    if (u < rest_s)
      gone = 0.0;
    else if (u < rest_s + half_s)
      gone = 0.05 * (u - rest_s) / half_s;
    else if (u < rest_s + half_s + pause_s)
      gone = 0.05;
    else
      gone = 0.05 + 0.05 * (u - rest_s - half_s - pause_s) / half_s;
    return from + sign * gone;
  };
  RestClock clock;
  std::set<int> pauses_seen;  // the cycles whose pause was seen as a rest
  for (int k = 0; k * kControlPeriodS <= 4 * cycle_s + 0.5; ++k) {
    const double t = k * kControlPeriodS, u = std::fmod(t, cycle_s);
    clock.Update(t, At(x(t)));
    if (clock.resting() && u > rest_s + half_s && u < rest_s + half_s + pause_s + 0.06)
      pauses_seen.insert(int(t / cycle_s));
  }
  EXPECT_EQ(pauses_seen.size(), 4u);
  ASSERT_EQ(clock.rest_lengths_s().size(), 4u);
  // Each rest with up to 0.02 s of look back and the 0.04 s to go leave_m
  // (on the 0.02 s ticks; the first has no look back).
  for (const double l : clock.rest_lengths_s())
    EXPECT_NEAR(l, rest_s + 0.05, 1.5 * kControlPeriodS);
  EXPECT_NEAR(clock.longest_move_m(), 0.1, 1e-9);
  // The time between the rests: the 0.61 s of moving and pausing, less
  // the 0.04 s it takes to go leave_m and the next rest's look back (0.55
  // s), within a tick.
  EXPECT_GE(clock.fastest_move_m_per_s(), 0.1 / (0.55 + kControlPeriodS));
  EXPECT_LE(clock.fastest_move_m_per_s(), 0.1 / (0.55 - kControlPeriodS));
}

TEST(RestClock, KeepsTheLastRests) {
  Cycle c;
  c.rests_s = {0.5, 3.0, 3.0, 3.0, 3.0, 3.0, 3.0, 3.0};
  const RestClockOptions o;
  RestClock clock(o);
  Feed(
      &clock, [&c](double t) { return c.X(t); }, 0.0, c.RestStart(7) + 1.0);
  // The 0.5 s rest has left the last six: 3 s are expected.
  ASSERT_EQ(int(clock.rest_lengths_s().size()), o.rests_kept);
  EXPECT_NEAR(clock.expected_end_s() - clock.rest_start_s(), 3.0, 2 * kControlPeriodS + 1e-9);
}

// The moves between rests: 10 cm in 0.4 s each (the Cycle's), kept as
// the longest and the fastest; moves out of the region are not.
TEST(RestClock, KeepsTheMovesBetweenRestsInTheRegion) {
  Cycle c;
  c.rests_s = {1.0, 1.0, 1.0, 1.0};
  RestClock clock;
  Feed(
      &clock, [&c](double t) { return c.X(t); }, 0.0, c.RestStart(3) + 0.5);
  // From one rest's start to the next's the points moved 10 cm; the time
  // between the rests is the move's 0.4 s less the 0.04 s it takes to go
  // leave_m (the rest ends then) and a tick: the speed errs high.
  EXPECT_NEAR(clock.longest_move_m(), 0.1, 1e-9);
  EXPECT_GE(clock.fastest_move_m_per_s(), 0.1 / 0.4);
  EXPECT_LE(clock.fastest_move_m_per_s(), 0.1 / 0.32);
  RestClock outside;
  for (int k = 0; k * kControlPeriodS <= c.RestStart(3) + 0.5; ++k) {
    const double t = k * kControlPeriodS;
    outside.Update(t, At(c.X(t)), /*in_region=*/c.X(t) < 0.05);
  }
  // Every move has one end outside (x = 0.1): none kept, the rests are.
  EXPECT_EQ(outside.longest_move_m(), 0.0);
  EXPECT_EQ(outside.rest_lengths_s().size(), 3u);
}

TEST(RestClock, RefusesOptionsThatAreNotValid) {
  RestClockOptions o;
  o.min_rests = 7;  // more than the six kept
  EXPECT_FALSE(o.IsValid(nullptr));
  o = {};
  o.leave_m = 0.001;  // under motion_m
  EXPECT_FALSE(o.IsValid(nullptr));
  EXPECT_TRUE(RestClockOptions{}.IsValid(nullptr));
}

}  // namespace
}  // namespace lynxstack::control
