#pragma once

// Synthetic turntable logs with known truth, for tests, the accuracy
// benchmark and notebooks_data: blocks riding a table exactly as the model
// says, sampled at a frame rate with Gaussian position and yaw noise, some
// samples replaced by gross outliers, optionally one block lifted off the
// table part-way.

#include <cstdint>
#include <optional>
#include <vector>

#include "lynxstack/core/course_world.h"
#include "lynxstack/estimators/turntable_model.h"

namespace lynxstack::estimators {

struct SyntheticLogSpec {
  TurntableEstimate truth;  // omega, centre, height, t_ref and tracks
  double t_start_s = 0.0;
  double duration_s = 10.0;
  double rate_hz = 30.0;
  double position_sigma_m = 0.001;
  double yaw_sigma_rad = 1.0 * M_PI / 180.0;
  // Share of samples replaced by an outlier: the true position moved by
  // outlier_magnitude_m in a uniformly random horizontal direction.
  double outlier_fraction = 0.0;
  double outlier_magnitude_m = 0.05;
  // If set, this track is picked up at removal_time_s: from then on its
  // samples rise at 0.2 m/s and drift outwards, as a block in a gripper.
  // With removal_drag_s > 0 it is first dragged for that long, turning at
  // half the table's rate (fingers closing on it, as the simulator shows a
  // gripper slowing a block before it lifts it).
  std::optional<std::size_t> removed_track;
  double removal_time_s = 0.0;
  double removal_drag_s = 0.0;
};

struct SyntheticLog {
  std::vector<BlockSample> samples;  // in time order
  std::vector<bool> is_outlier;      // per sample
};

SyntheticLog MakeSyntheticLog(const SyntheticLogSpec& spec, std::uint64_t seed);

}  // namespace lynxstack::estimators
