#include "lynxstack/estimators/turntable_fit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "lynxstack/core/geometry.h"
#include "lynxstack/estimators/synthetic_log.h"

namespace lynxstack::estimators {
namespace {

SyntheticLogSpec FiveBlocks(double omega = 0.5) {
  SyntheticLogSpec spec;
  spec.truth.omega_rad_per_s = omega;
  spec.truth.center_m = {0.002, -0.003};
  spec.truth.height_m = 0.06;
  spec.truth.t_ref_s = 0.0;
  const double radii[] = {0.06, 0.065, 0.07, 0.055, 0.01};
  for (int i = 0; i < 5; ++i) {
    spec.truth.tracks.push_back(
        {BlockName(BlockKind::kDynamic, i + 1), radii[i], i * 2 * M_PI / 5, 0.1 * i});
  }
  return spec;
}

TEST(TurntableFit, RecoversTheTruthFromAGaussianLog) {
  const SyntheticLogSpec spec = FiveBlocks();
  const SyntheticLog log = MakeSyntheticLog(spec, 1);
  const TurntableFitResult fit = FitTurntable(log.samples);
  ASSERT_TRUE(fit.ok()) << fit.message;
  EXPECT_NEAR(fit.estimate.omega_rad_per_s, 0.5, 5 * fit.omega_std_rad_per_s);
  EXPECT_LT(fit.omega_std_rad_per_s, 1e-3);
  EXPECT_NEAR(fit.estimate.center_m.x(), 0.002, 5 * fit.center_std_m.x());
  EXPECT_NEAR(fit.estimate.center_m.y(), -0.003, 5 * fit.center_std_m.y());
  EXPECT_NEAR(fit.estimate.height_m, 0.06, 1e-3);
  EXPECT_EQ(fit.outliers, 0);
  EXPECT_NEAR(fit.position_residual_rms_m, std::sqrt(3.0) * 0.001, 0.0002);
  EXPECT_NEAR(fit.reduced_chi_square, 1.0, 0.1);
  for (const BlockFitReport& b : fit.blocks) {
    EXPECT_TRUE(b.on_table);
    const BlockTrack* truth = nullptr;
    for (const BlockTrack& t : spec.truth.tracks) {
      if (t.name == b.name) truth = &t;
    }
    ASSERT_NE(truth, nullptr);
    EXPECT_NEAR(b.radius_m, truth->radius_m, 5 * b.radius_std_m + 1e-6) << b.name;
  }
}

}  // namespace
}  // namespace lynxstack::estimators

namespace lynxstack::estimators {
namespace {

TEST(TurntableFit, FixedCentreAndPositionsOnly) {
  const SyntheticLogSpec spec = FiveBlocks(-0.8);
  const SyntheticLog log = MakeSyntheticLog(spec, 2);
  TurntableFitOptions options;
  options.fixed_center_m = spec.truth.center_m;
  options.use_yaw = false;
  const TurntableFitResult fit = FitTurntable(log.samples, options);
  ASSERT_TRUE(fit.ok()) << fit.message;
  EXPECT_NEAR(fit.estimate.omega_rad_per_s, -0.8, 5 * fit.omega_std_rad_per_s);
  EXPECT_EQ(fit.estimate.center_m, spec.truth.center_m);
  EXPECT_EQ(fit.center_std_m, Eigen::Vector2d::Zero());
}

TEST(TurntableFit, CountsOutliersAndDetectsABlockLeavingTheTable) {
  SyntheticLogSpec spec = FiveBlocks();
  spec.outlier_fraction = 0.10;
  spec.removed_track = 2;
  spec.removal_time_s = 6.0;
  const SyntheticLog log = MakeSyntheticLog(spec, 3);
  const TurntableFitResult fit = FitTurntable(log.samples);
  ASSERT_TRUE(fit.ok()) << fit.message;
  EXPECT_NEAR(fit.estimate.omega_rad_per_s, 0.5, 5 * fit.omega_std_rad_per_s);
  int true_outliers = 0;
  for (std::size_t i = 0; i < log.samples.size(); ++i) {
    const bool after_removal =
        log.samples[i].name == spec.truth.tracks[2].name && log.samples[i].capture_time_s >= 6.0;
    true_outliers += log.is_outlier[i] && !after_removal ? 1 : 0;
  }
  // A 5 cm outlier is 50 sigma: every one is caught, and no inlier is
  // (5-sigma threshold on the 3-D residual: P ~ 1e-5 per sample).
  // Outliers just before the lift count as part of it (at most a frame or two).
  EXPECT_LE(fit.outliers, true_outliers);
  EXPECT_GE(fit.outliers, true_outliers - 2);
  for (const BlockFitReport& b : fit.blocks) {
    if (b.name == spec.truth.tracks[2].name) {
      EXPECT_TRUE(b.left_table);
      // The lifted block leaves the 5-sigma tube within a few frames.
      EXPECT_NEAR(b.left_at_s, 6.0, 0.2);
    } else {
      EXPECT_FALSE(b.left_table) << b.name;
    }
  }
}

TEST(TurntableFit, LeavesOutBlocksThatDoNotMove) {
  SyntheticLogSpec spec = FiveBlocks();
  SyntheticLog log = MakeSyntheticLog(spec, 4);
  // A static block, measured with the same noise.
  SyntheticLogSpec still;
  still.truth.omega_rad_per_s = 0.0;
  still.truth.center_m = {0.1, -0.25};
  still.truth.height_m = 0.01;
  still.truth.tracks = {{"cube_static2", 0.0, 0.0, 0.3}};
  const SyntheticLog static_log = MakeSyntheticLog(still, 5);
  log.samples.insert(log.samples.end(), static_log.samples.begin(), static_log.samples.end());
  const TurntableFitResult fit = FitTurntable(log.samples);
  ASSERT_TRUE(fit.ok()) << fit.message;
  for (const BlockFitReport& b : fit.blocks)
    EXPECT_EQ(b.on_table, b.name != "cube_static2") << b.name;
  EXPECT_NEAR(fit.estimate.omega_rad_per_s, 0.5, 5 * fit.omega_std_rad_per_s);
  // Only static blocks: nothing to fit.
  EXPECT_EQ(FitTurntable(static_log.samples).status, FitStatus::kNoMovingBlocks);
}

TEST(TurntableFit, TooFewSamplesAndTooShortAnArc) {
  SyntheticLogSpec spec = FiveBlocks();
  spec.duration_s = 0.2;  // 7 frames per block
  EXPECT_EQ(FitTurntable(MakeSyntheticLog(spec, 6).samples).status, FitStatus::kNoMovingBlocks);
  EXPECT_EQ(FitTurntable({}).status, FitStatus::kTooFewSamples);
  // A slow table seen briefly with a poor sensor: 0.5 s at 0.02 rad/s, 3 mm
  // and 5 degrees of noise: the rate is not pinned down.
  spec = FiveBlocks(0.02);
  spec.duration_s = 0.5;
  spec.rate_hz = 40.0;
  spec.position_sigma_m = 0.003;
  spec.yaw_sigma_rad = 5 * M_PI / 180;
  TurntableFitOptions options;
  options.position_sigma_m = 0.003;
  options.yaw_sigma_rad = 5 * M_PI / 180;
  options.min_motion_yaw_rad = 0.0;  // count the blocks as on the table
  const TurntableFitResult fit = FitTurntable(MakeSyntheticLog(spec, 7).samples, options);
  EXPECT_EQ(fit.status, FitStatus::kNotIdentifiable) << fit.message;
  EXPECT_NE(fit.message.find("arc is too short"), std::string::npos);
}

TEST(TurntableFit, SampleOrderDoesNotMatter) {
  const SyntheticLog log = MakeSyntheticLog(FiveBlocks(), 8);
  std::vector<BlockSample> reversed(log.samples.rbegin(), log.samples.rend());
  const TurntableFitResult a = FitTurntable(log.samples), b = FitTurntable(reversed);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_NEAR(a.estimate.omega_rad_per_s, b.estimate.omega_rad_per_s, 1e-10);
}

TEST(TurntableFit, RejectsBadOptionsAndNonFiniteSamples) {
  TurntableFitOptions options;
  options.position_sigma_m = 0.0;
  EXPECT_EQ(FitTurntable(MakeSyntheticLog(FiveBlocks(), 9).samples, options).status,
            FitStatus::kInvalidInput);
  std::vector<BlockSample> samples = MakeSyntheticLog(FiveBlocks(), 9).samples;
  samples[3].X_WB.translation().x() = std::nan("");
  EXPECT_EQ(FitTurntable(samples).status, FitStatus::kInvalidInput);
}

}  // namespace
}  // namespace lynxstack::estimators
