// The estimators' options: defaults valid, each bad field named.

#include <gtest/gtest.h>

#include <cmath>

#include "lynxstack/estimators/synthetic_log.h"
#include "lynxstack/estimators/turntable_fit.h"
#include "lynxstack/estimators/turntable_tracker.h"
#include "test_utils/options_checks.h"

namespace lynxstack::estimators {
namespace {

using lynxstack::test::ExpectDefaultsValidAndEachBadFieldNamed;
const double kNan = std::nan("");

TEST(TurntableFitOptions, DefaultsValidAndEachBadFieldNamed) {
  ExpectDefaultsValidAndEachBadFieldNamed<TurntableFitOptions>({
      {"position_sigma_m", [](auto& o) { o.position_sigma_m = 0.0; }},
      {"position_sigma_m", [](auto& o) { o.position_sigma_m = INFINITY; }},
      {"yaw_sigma_rad", [](auto& o) { o.yaw_sigma_rad = kNan; }},
      {"fixed_center_m", [](auto& o) { o.fixed_center_m = Eigen::Vector2d(kNan, 0.0); }},
      {"robust_scale_sigma", [](auto& o) { o.robust_scale_sigma = 0.0; }},
      {"outlier_threshold_sigma", [](auto& o) { o.outlier_threshold_sigma = -1.0; }},
      {"min_motion_m", [](auto& o) { o.min_motion_m = -0.01; }},
      {"min_motion_yaw_rad", [](auto& o) { o.min_motion_yaw_rad = kNan; }},
      {"min_samples_per_block", [](auto& o) { o.min_samples_per_block = 2; }},
      {"left_min_samples", [](auto& o) { o.left_min_samples = 0; }},
      {"max_relative_omega_std", [](auto& o) { o.max_relative_omega_std = 0.0; }},
      {"max_iterations", [](auto& o) { o.max_iterations = 0; }},
  });
}

TEST(TrackerOptions, DefaultsValidAndEachBadFieldNamed) {
  ExpectDefaultsValidAndEachBadFieldNamed<TrackerOptions>({
      {"window_s", [](auto& o) { o.window_s = 0.0; }},
      {"window_s", [](auto& o) { o.window_s = INFINITY; }},
      {"steps_per_solve", [](auto& o) { o.steps_per_solve = 0; }},
      {"gate_sigma", [](auto& o) { o.gate_sigma = kNan; }},
      {"gate_reject_count", [](auto& o) { o.gate_reject_count = 0; }},
      {"max_track_radius_m", [](auto& o) { o.max_track_radius_m = 0.0; }},
      {"fit.left_min_samples", [](auto& o) { o.fit.left_min_samples = -3; }},
  });
}

// A fit with a bad option says which, and fits nothing.
TEST(TurntableFitOptions, FitRefusesBadOptionsByName) {
  TurntableFitOptions options;
  options.min_motion_m = kNan;
  const TurntableFitResult r = FitTurntable({}, options);
  EXPECT_EQ(r.status, FitStatus::kInvalidInput);
  EXPECT_NE(r.message.find("min_motion_m = nan"), std::string::npos) << r.message;
}

// The fit's one-line report: the rate with its uncertainty and the effort;
// a failure's status and message.
TEST(TurntableFitResult, BriefReportSaysTheRateAndTheEffort) {
  SyntheticLogSpec spec;
  spec.truth.omega_rad_per_s = 0.5;
  spec.truth.height_m = 0.06;
  for (int i = 0; i < 3; ++i) {
    spec.truth.tracks.push_back(
        {BlockName(BlockKind::kDynamic, i + 1), 0.03 + 0.02 * i, 2.0 * i, 0.1});
  }
  spec.duration_s = 4.0;
  const TurntableFitResult r = FitTurntable(MakeSyntheticLog(spec, 7).samples);
  ASSERT_TRUE(r.ok()) << r.message;
  const std::string report = r.BriefReport();
  EXPECT_EQ(report.rfind("ok: omega 0.5", 0), 0u) << report;
  EXPECT_NE(report.find(", 3 blocks, "), std::string::npos) << report;
  EXPECT_GT(r.solve_time_s, 0.0);
  const TurntableFitResult empty = FitTurntable({});
  EXPECT_FALSE(empty.ok());
  EXPECT_EQ(empty.BriefReport().rfind(ToString(empty.status), 0), 0u) << empty.BriefReport();
  EXPECT_NE(empty.BriefReport().find(empty.message), std::string::npos) << empty.BriefReport();
}

}  // namespace
}  // namespace lynxstack::estimators
