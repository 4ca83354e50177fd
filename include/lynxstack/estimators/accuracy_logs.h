#pragma once

// The accuracy benchmark's seeded logs and what an estimate of one is
// judged against (bench_estimator_accuracy, and the tracker's test of the
// same draw): a synthetic log drawn over rates, radii, noise levels and
// lengths under one of three conditions; the samples an oracle would keep
// of it; and the Cramer-Rao bound of omega over those samples.

#include <cmath>
#include <vector>

#include "lynxstack/core/random_stream.h"
#include "lynxstack/estimators/synthetic_log.h"
#include "lynxstack/estimators/turntable_fit.h"
#include "lynxstack/estimators/turntable_tracker.h"

namespace lynxstack::estimators {

enum class LogCondition {
  kGaussian,      // Gaussian noise only
  kOutliers,      // and 10 % gross outliers of 5 cm
  kBlockRemoved,  // and the first block lifted off at 40 to 70 % of the log
};

// One log's spec: omega 0.3 to 1 rad/s (turning backwards one time in
// five), the centre within 5 mm of the origin, 2 to 5 blocks at radii 1 to
// 8.5 cm, 1 s to max_duration_s long, at 30 or 50 Hz, position noise 0.5 to
// 3 mm, yaw noise 0.5 to 3 degrees, starting in the first 50 s.
SyntheticLogSpec DrawAccuracyLogSpec(RandomStream& rng, LogCondition condition,
                                     double max_duration_s);

// The samples of `log` an oracle keeps: not outliers, not of the lifted
// block from its lift on, captured within [from_s, to_s].
std::vector<BlockSample> OracleSamples(const SyntheticLogSpec& spec, const SyntheticLog& log,
                                       double from_s, double to_s);

// The Cramer-Rao standard deviation of omega at the truth from `kept`, over
// the tracks those samples see (a block lifted off a window before has none
// there, and no parameters).
double OmegaBoundOverSeenTracks(const SyntheticLogSpec& spec, const std::vector<BlockSample>& kept,
                                const TurntableFitOptions& options);

// The tracker fed `log` a frame (the samples of one capture time) at a
// time, as a match feeds it, and its estimate at its last successful solve.
struct TrackedLog {
  bool solved = false;         // some solve succeeded
  bool solver_failed = false;  // some Update returned kSolverFailed
  // NaN unless solved.
  double omega_hat_rad_per_s = NAN, omega_std_rad_per_s = NAN;
  double solved_at_s = NAN;  // the last successful solve's frame time
};
TrackedLog TrackFrameByFrame(const SyntheticLog& log, const TrackerOptions& options);

}  // namespace lynxstack::estimators
