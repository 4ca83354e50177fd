#include "lynxstack/estimators/accuracy_logs.h"

#include <algorithm>
#include <cmath>

#include "lynxstack/estimators/cramer_rao.h"

namespace lynxstack::estimators {

SyntheticLogSpec DrawAccuracyLogSpec(RandomStream& rng, LogCondition condition,
                                     double max_duration_s) {
  SyntheticLogSpec spec;
  // The magnitude drawn before the sign (the operands of a product are
  // unsequenced: the bench drew them so on GCC, and its figures stand on it).
  const double omega_magnitude = rng.Uniform(0.3, 1.0);
  const bool backwards = rng.Uniform01() < 0.2;
  spec.truth.omega_rad_per_s = omega_magnitude * (backwards ? -1.0 : 1.0);
  spec.truth.center_m = {rng.Uniform(-0.005, 0.005), rng.Uniform(-0.005, 0.005)};
  spec.truth.height_m = 0.06;
  const int num_blocks = 2 + int(rng.UniformIndex(4));  // 2..5
  for (int b = 0; b < num_blocks; ++b) {
    spec.truth.tracks.push_back({BlockName(BlockKind::kDynamic, b + 1), rng.Uniform(0.01, 0.085),
                                 rng.Uniform(-M_PI, M_PI), rng.Uniform(0.0, M_PI / 2)});
  }
  spec.duration_s = rng.Uniform(1.0, max_duration_s);
  spec.rate_hz = rng.Uniform01() < 0.5 ? 30.0 : 50.0;
  spec.position_sigma_m = rng.Uniform(0.0005, 0.003);
  spec.yaw_sigma_rad = rng.Uniform(0.5, 3.0) * M_PI / 180.0;
  spec.t_start_s = rng.Uniform(0.0, 50.0);
  spec.truth.t_ref_s = spec.t_start_s;
  if (condition == LogCondition::kOutliers) spec.outlier_fraction = 0.10;
  if (condition == LogCondition::kBlockRemoved) {
    spec.removed_track = 0;
    spec.removal_time_s = spec.t_start_s + rng.Uniform(0.4, 0.7) * spec.duration_s;
  }
  return spec;
}

std::vector<BlockSample> OracleSamples(const SyntheticLogSpec& spec, const SyntheticLog& log,
                                       double from_s, double to_s) {
  std::vector<BlockSample> kept;
  for (std::size_t i = 0; i < log.samples.size(); ++i) {
    const BlockSample& s = log.samples[i];
    if (log.is_outlier[i]) continue;
    if (s.capture_time_s < from_s || s.capture_time_s > to_s) continue;
    if (spec.removed_track && s.name == spec.truth.tracks[*spec.removed_track].name &&
        s.capture_time_s >= spec.removal_time_s)
      continue;
    kept.push_back(s);
  }
  return kept;
}

double OmegaBoundOverSeenTracks(const SyntheticLogSpec& spec, const std::vector<BlockSample>& kept,
                                const TurntableFitOptions& options) {
  TurntableEstimate seen = spec.truth;
  seen.tracks.clear();
  for (const BlockTrack& track : spec.truth.tracks) {
    if (std::any_of(kept.begin(), kept.end(),
                    [&](const BlockSample& s) { return s.name == track.name; }))
      seen.tracks.push_back(track);
  }
  return OmegaCramerRaoStd(seen, kept, options);
}

TrackedLog TrackFrameByFrame(const SyntheticLog& log, const TrackerOptions& options) {
  TurntableTracker tracker(options);
  TrackedLog out;
  for (std::size_t i = 0; i < log.samples.size();) {
    std::size_t j = i;
    while (j < log.samples.size() && log.samples[j].capture_time_s == log.samples[i].capture_time_s)
      ++j;
    const TrackerStatus status =
        tracker.Update({log.samples.begin() + long(i), log.samples.begin() + long(j)});
    out.solver_failed = out.solver_failed || status == TrackerStatus::kSolverFailed;
    if (tracker.statistics().solved_last_update) {
      out.solved = true;
      out.omega_hat_rad_per_s = tracker.estimate().omega_rad_per_s;
      out.omega_std_rad_per_s = tracker.omega_std_rad_per_s();
      out.solved_at_s = log.samples[i].capture_time_s;
    }
    i = j;
  }
  return out;
}

}  // namespace lynxstack::estimators
