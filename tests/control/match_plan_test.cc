#include "lynxstack/control/policies/match_plan.h"

#include <gtest/gtest.h>

namespace lynxstack::control {
namespace {

TEST(MatchPlan, AloneAllStaticsGoFirst) {
  MatchPlanInputs in;
  in.statics_left = 4;
  in.dynamics_left = 5;
  // 4 statics at 2.8 s and 5 dynamics at 3.8 s fit in 60 s: every order
  // places all 9, and statics at the bottom score most.
  const MatchPlanChoice c = ChooseOrder(in);
  EXPECT_EQ(c.statics_first, 4);
  // Layers 1-4 static (2k + 0.5), 5-9 dynamic 3 (2k + 0.6).
  double expected = 0.0;
  for (int k = 1; k <= 4; ++k) expected += 2.0 * k + 0.5;
  for (int k = 5; k <= 9; ++k) expected += 3.0 * (2.0 * k + 0.6);
  EXPECT_NEAR(c.expected_points, expected, 1e-9);
}

TEST(MatchPlan, AnOpponentTakingTurntableBlocksMakesThemGoFirst) {
  MatchPlanInputs in;
  in.statics_left = 4;
  in.dynamics_left = 5;
  in.opponent_value_per_dynamic = 20.0;
  in.opponent_take_rate_per_s = 0.2;  // one every 5 s, about the seed policy's pace
  EXPECT_EQ(ChooseOrder(in).statics_first, 0);
  // For any order, a faster opponent leaves fewer points.
  for (int k = 0; k <= 4; ++k) {
    double last = 1e9;
    for (const double lambda : {0.0, 0.1, 0.2, 0.3, 0.4}) {
      in.opponent_take_rate_per_s = lambda;
      EXPECT_LE(ExpectedPoints(in, k), last + 1e-9) << "k = " << k << ", lambda = " << lambda;
      last = ExpectedPoints(in, k);
    }
  }
}

TEST(MatchPlan, TheClockStopsThePlan) {
  MatchPlanInputs in;
  in.statics_left = 4;
  in.dynamics_left = 5;
  in.time_left_s = 10.0;  // two dynamic cycles, or three static ones
  // Two dynamics (7.6 s) and no static after them (10.4 s); or one static
  // and one dynamic (6.6 s, a second would end at 10.4 s).
  EXPECT_NEAR(ExpectedPoints(in, 0), 3.0 * (2.0 + 0.6) + 3.0 * (4.0 + 0.6), 1e-9);
  EXPECT_NEAR(ExpectedPoints(in, 1), (2.0 + 0.5) + 3.0 * (4.0 + 0.6), 1e-9);
  in.time_left_s = 0.5;
  EXPECT_EQ(ChooseOrder(in).expected_points, 0.0);
}

}  // namespace
}  // namespace lynxstack::control
