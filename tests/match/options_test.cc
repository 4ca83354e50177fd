// The match's options: defaults valid, each bad field named.

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "lynxstack/control/policies/optimal_policy.h"
#include "lynxstack/estimators/turntable_tracker.h"
#include "lynxstack/match/match.h"
#include "test_utils/options_checks.h"

namespace lynxstack::match {
namespace {

TEST(MatchOptions, DefaultsValidAndEachBadFieldNamed) {
  ::lynxstack::test::ExpectDefaultsValidAndEachBadFieldNamed<MatchOptions>({
      {"duration_s", [](auto& o) { o.duration_s = 0.0; }},
      {"duration_s", [](auto& o) { o.duration_s = std::nan(""); }},
      {"sensing.rate_hz", [](auto& o) { o.sensing.rate_hz = -30.0; }},
      {"red_options.tracker_solve_every", [](auto& o) { o.red_options.tracker_solve_every = 0; }},
  });
}

// policy_factory.h keeps the tracker's header out and states its default again.
TEST(PolicyOptions, TrackerSolveEveryIsTheTrackersDefault) {
  EXPECT_EQ(PolicyOptions{}.tracker_solve_every, estimators::TrackerOptions{}.solve_every);
}

// The optimal policy plans round the other arm's forecast; without it
// (the proximity veto it had until 2026-12 is gone) it refuses to play,
// and "optimal-forecast", its name while it was the veto's alternative,
// is read as "optimal".
TEST(PolicyOptions, TheOptimalPolicyRefusesToPlayWithoutTheForecast) {
  control::OptimalPolicyOptions o;
  EXPECT_TRUE(o.opponent.forecast);
  EXPECT_NO_THROW(control::OptimalPolicy(Team::kRed, o));
  o.opponent.forecast = false;
  EXPECT_THROW(control::OptimalPolicy(Team::kRed, o), std::invalid_argument);
  PolicyKind kind = PolicyKind::kNone;
  EXPECT_TRUE(control::ParsePolicyKind("optimal-forecast", &kind));
  EXPECT_EQ(kind, PolicyKind::kOptimal);
  EXPECT_STREQ(control::ToString(kind), "optimal");
}

}  // namespace
}  // namespace lynxstack::match
