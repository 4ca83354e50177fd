#include "lynxstack/estimators/turntable_fit.h"

#include <cmath>

#include <gtest/gtest.h>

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
    spec.truth.tracks.push_back({BlockName(BlockKind::kDynamic, i + 1), radii[i],
                                 i * 2 * M_PI / 5, 0.1 * i});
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
