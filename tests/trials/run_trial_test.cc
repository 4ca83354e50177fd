// Trials in this process: the interception sweep's draws cover what it
// says, and an interception trial plays the real stack (Bullet, the
// tracker on Ceres, the planner on Ipopt) to a lifted block.
#include "lynxstack/trials/run_trial.h"

#include <gtest/gtest.h>

#include <cmath>

namespace lynxstack::trials {
namespace {

TEST(DrawInterceptCase, CoversTheSweepOverTenThousandSeeds) {
  int ccw = 0, camera = 0, slow = 0, fast = 0, inner = 0, outer = 0;
  for (std::uint64_t seed = 1; seed <= 10000; ++seed) {
    const InterceptCase c = DrawInterceptCase(seed, std::nullopt);
    const double speed = std::abs(c.rate_rad_per_s);
    ASSERT_GE(speed, 0.3);
    ASSERT_LT(speed, 1.0);
    ASSERT_GE(c.radius_m, 0.010);
    ASSERT_LT(c.radius_m, 0.080);
    ASSERT_GE(c.phase_rad, -M_PI);
    ASSERT_LT(c.phase_rad, M_PI);
    ccw += c.rate_rad_per_s > 0;
    camera += c.sensing == SensingPreset::kCamera;
    slow += speed < 0.4;
    fast += speed > 0.9;
    inner += c.radius_m < 0.02;
    outer += c.radius_m > 0.07;
    // The same seed draws the same case; a fixed preset overrides the draw
    // and nothing else.
    const InterceptCase again = DrawInterceptCase(seed, SensingPreset::kExact);
    EXPECT_EQ(again.rate_rad_per_s, c.rate_rad_per_s);
    EXPECT_EQ(again.sensing, SensingPreset::kExact);
  }
  // Binomial(10000, p): 5 standard deviations either side.
  EXPECT_NEAR(ccw, 5000, 250);
  EXPECT_NEAR(camera, 5000, 250);
  EXPECT_NEAR(slow, 1429, 175);  // p = 1/7
  EXPECT_NEAR(fast, 1429, 175);
  EXPECT_NEAR(inner, 1429, 175);
  EXPECT_NEAR(outer, 1429, 175);
}

TEST(RunTrial, AnInterceptionTrialLiftsTheBlockAndItsRowIsTheSameEachTime) {
  TrialSettings s;
  s.test = TrialTest::kIntercept;
  s.trials = 3;
  s.first_seed = 1;
  for (int i = 0; i < 3; ++i) {
    const TrialRow a = RunTrial(s, i);
    ASSERT_EQ(a.status, TrialStatus::kOk);
    EXPECT_TRUE(a.lifted.value_or(false)) << i;
    ASSERT_TRUE(a.time_to_grasp_s.has_value());
    // The tracker waits a second for its first estimate; the match's
    // cycle puts the grasp well inside the trial's 20 s.
    EXPECT_GT(*a.time_to_grasp_s, 1.0);
    EXPECT_LT(*a.time_to_grasp_s, 10.0);
    // The rate at the grasp within 3 of the tracker's own standard
    // deviations (which must be honest and small: under 0.02 rad/s).
    ASSERT_TRUE(a.omega_estimate_rad_per_s && a.omega_std_rad_per_s);
    EXPECT_LT(*a.omega_std_rad_per_s, 0.02);
    EXPECT_LT(std::abs(*a.omega_estimate_rad_per_s - *a.rate_rad_per_s),
              3 * *a.omega_std_rad_per_s + 1e-4)
        << i;
    const TrialRow b = RunTrial(s, i);
    TrialRow a_untimed = a, b_untimed = b;
    for (TrialRow* r : {&a_untimed, &b_untimed}) {
      r->planner_ms_median.reset();
      r->planner_ms_max.reset();
      r->wall_time_s = 0;
    }
    EXPECT_EQ(ToCsv(a_untimed), ToCsv(b_untimed));
  }
}

TEST(RunTrial, InvalidSettingsAndIndicesThrow) {
  TrialSettings s;
  s.trials = 0;
  EXPECT_THROW(RunTrial(s, 0), std::invalid_argument);
  s.trials = 2;
  EXPECT_THROW(RunTrial(s, 2), std::invalid_argument);
  s.policy = control::PolicyKind::kNone;
  EXPECT_THROW(RunTrial(s, 0), std::invalid_argument);
}

}  // namespace
}  // namespace lynxstack::trials
