#pragma once

// The offline fit's settings (turntable_fit.h): the measurement sigmas, the
// robust loss and the outlier test, and the test that says a block is on
// the table (on_table.h, which the online tracker shares).

#include <Eigen/Core>
#include <cmath>
#include <optional>
#include <string>

namespace lynxstack::estimators {

struct TurntableFitOptions {
  double position_sigma_m = 0.001;
  double yaw_sigma_rad = 1.0 * M_PI / 180.0;
  bool use_yaw = true;
  // Holds the centre at this value (from an earlier calibration).
  std::optional<Eigen::Vector2d> fixed_center_m;
  double robust_scale_sigma = 3.0;       // Cauchy scale, in sigmas
  double outlier_threshold_sigma = 5.0;  // |residual| (3-D position: norm)
  // A block is on the table if its positions spread by more than this
  // (twice the 90th percentile of their distances from the median; at
  // least 6 position sigmas, on_table.h), or its
  // yaw turns by more than min_motion_yaw_rad (least-squares rate times
  // span). The tracker adopts new blocks by the same test.
  double min_motion_m = 0.010;
  double min_motion_yaw_rad = 0.3;
  int min_samples_per_block = 10;
  // Left the table: every sample from some time on, at least this many, is
  // an outlier.
  int left_min_samples = 5;
  // The rate counts as identified when its standard deviation is below
  // this share of |omega| (plus 0.005 rad/s).
  double max_relative_omega_std = 0.1;
  // Scale the covariance by the reduced chi-square (the sigmas given are
  // then only relative weights). Off: the sigmas are trusted.
  bool scale_covariance_by_residuals = false;
  int max_iterations = 100;

  bool IsValid(std::string* why) const;
};

}  // namespace lynxstack::estimators
