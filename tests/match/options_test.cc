// The match's options: defaults valid, each bad field named.

#include <gtest/gtest.h>

#include <cmath>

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

}  // namespace
}  // namespace lynxstack::match
