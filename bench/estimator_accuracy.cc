// Accuracy of the turntable estimators against the physical limit.
//
//   build/bin/bench_estimator_accuracy [--logs N] [--seed S] [--json] [--per-log FILE.csv]
//                                      [--tracker [--solve-every K]]
//
// For each of N seeded synthetic logs (lynxstack::estimators::
// MakeSyntheticLog) with known truth, drawn over rates, radii, noise levels
// and window lengths, some with 10 % gross outliers of 5 cm and some with a
// block lifted off mid-log, it fits the log and computes the Cramer-Rao
// bound of omega at the truth (cramer_rao.h; for outlier logs, from the
// inlier samples, for a lifted block, from its samples before the lift).
// Reported per condition: RMS of (omega_hat - omega) / CRLB std (the
// efficiency ratio: 1 is the limit), and the coverage of the reported
// 1-sigma interval |omega_hat - omega| <= omega_std. --per-log writes a row
// per log (condition, its draw, omega_hat, omega_std, the bound; the fit's
// status), what notebooks_data/notebooks/estimator_vs_crlb.ipynb plots.
//
// --tracker runs the online tracker instead (turntable_tracker.h, its
// default 1 s window, one warm Gauss-Newton step a solve, a solve every K
// frames): the log is fed frame by frame (the samples of one capture time)
// and judged at its last successful solve, against the bound of what the tracker's
// window held then (the oracle's samples of the last window_s before it).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "lynxstack/core/random_stream.h"
#include "lynxstack/estimators/accuracy_logs.h"
#include "lynxstack/estimators/synthetic_log.h"
#include "lynxstack/estimators/turntable_fit.h"
#include "lynxstack/estimators/turntable_tracker.h"

using namespace lynxstack;
using namespace lynxstack::estimators;

namespace {

// In LogCondition's order.
enum Condition { kGaussian, kOutliers, kRemoved, kNumConditions };
const char* kConditionNames[] = {"gaussian", "outliers_10pct_5cm", "block_removed"};

// One estimate of a log's omega, and the span of samples it stands on.
struct Estimate {
  bool ok = false;
  std::string status;
  double omega_hat = NAN, omega_std = NAN;
  double from_s = -INFINITY, to_s = INFINITY;
};

Estimate Fit(const SyntheticLog& log, const TurntableFitOptions& options) {
  const TurntableFitResult fit = FitTurntable(log.samples, options);
  return {fit.ok(), ToString(fit.status), fit.estimate.omega_rad_per_s, fit.omega_std_rad_per_s};
}

Estimate Track(const SyntheticLog& log, const TurntableFitOptions& fit, int solve_every) {
  TrackerOptions options;
  options.fit = fit;
  options.solve_every = solve_every;
  const TrackedLog tracked = TrackFrameByFrame(log, options);
  // Judged at the last successful solve; a failure counts only if none
  // succeeded.
  Estimate e;
  e.ok = tracked.solved;
  e.status = tracked.solved ? "ok" : tracked.solver_failed ? "solver_failed" : "waiting";
  e.omega_hat = tracked.omega_hat_rad_per_s;
  e.omega_std = tracked.omega_std_rad_per_s;
  if (tracked.solved) {  // else the span stays all time, as for the fit
    e.to_s = tracked.solved_at_s;
    e.from_s = e.to_s - options.window_s;
  }
  return e;
}

struct Tally {
  int logs = 0, failed = 0, covered = 0;
  double sum_ratio2 = 0.0;
  double sum_err2 = 0.0, sum_crlb2 = 0.0;
};

}  // namespace

int main(int argc, char** argv) {
  int logs = 1000;
  std::uint64_t seed = 1;
  bool json = false;
  bool tracker = false;
  int solve_every = TrackerOptions{}.solve_every;
  bool solve_every_given = false;
  std::FILE* per_log = nullptr;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--logs") && i + 1 < argc) {
      logs = std::atoi(argv[++i]);
    } else if (!std::strcmp(argv[i], "--seed") && i + 1 < argc) {
      seed = std::strtoull(argv[++i], nullptr, 10);
    } else if (!std::strcmp(argv[i], "--json")) {
      json = true;
    } else if (!std::strcmp(argv[i], "--tracker")) {
      tracker = true;
    } else if (!std::strcmp(argv[i], "--solve-every") && i + 1 < argc &&
               std::atoi(argv[i + 1]) >= 1) {
      solve_every = std::atoi(argv[++i]);
      solve_every_given = true;
    } else if (!std::strcmp(argv[i], "--per-log") && i + 1 < argc) {
      per_log = std::fopen(argv[++i], "w");
      if (per_log == nullptr) {
        std::fprintf(stderr, "bench_estimator_accuracy: %s: cannot be written\n", argv[i]);
        return 1;
      }
      std::fprintf(per_log,
                   "log,condition,omega_true_rad_per_s,blocks,duration_s,rate_hz,"
                   "position_sigma_m,status,omega_hat_rad_per_s,omega_std_rad_per_s,"
                   "crlb_std_rad_per_s\n");
    } else {
      std::fprintf(stderr,
                   "usage: %s [--logs N] [--seed S] [--json] [--per-log FILE.csv] [--tracker "
                   "[--solve-every K>=1]]\n",
                   argv[0]);
      return 2;
    }
  }
  if (solve_every_given && !tracker) {
    std::fprintf(stderr, "bench_estimator_accuracy: --solve-every: only with --tracker\n");
    return 2;
  }
  RandomStream rng(seed);
  Tally tally[kNumConditions];
  for (int k = 0; k < logs; ++k) {
    const Condition condition = Condition(k % kNumConditions);
    const SyntheticLogSpec spec = DrawAccuracyLogSpec(rng, LogCondition(condition), 10.0);
    const int num_blocks = int(spec.truth.tracks.size());
    const SyntheticLog log = MakeSyntheticLog(spec, rng.UniformIndex(1ull << 62));
    TurntableFitOptions options;
    options.position_sigma_m = spec.position_sigma_m;
    options.yaw_sigma_rad = spec.yaw_sigma_rad;
    const Estimate fit = tracker ? Track(log, options, solve_every) : Fit(log, options);
    // The bound from what an oracle would keep: inliers, before the lift,
    // within the estimate's span, over the tracks those samples see (a block
    // lifted off a window before the tracker's last solve has none there).
    const double crlb =
        OmegaBoundOverSeenTracks(spec, OracleSamples(spec, log, fit.from_s, fit.to_s), options);
    Tally& t = tally[condition];
    ++t.logs;
    if (per_log != nullptr) {
      std::fprintf(per_log, "%d,%s,%.17g,%d,%.17g,%g,%.17g,%s,%.17g,%.17g,%.17g\n", k,
                   kConditionNames[condition], spec.truth.omega_rad_per_s, num_blocks,
                   spec.duration_s, spec.rate_hz, spec.position_sigma_m, fit.status.c_str(),
                   fit.omega_hat, fit.omega_std, crlb);
    }
    if (!fit.ok) {
      ++t.failed;
      continue;
    }
    const double err = fit.omega_hat - spec.truth.omega_rad_per_s;
    t.sum_ratio2 += (err / crlb) * (err / crlb);
    t.sum_err2 += err * err;
    t.sum_crlb2 += crlb * crlb;
    t.covered += std::abs(err) <= fit.omega_std ? 1 : 0;
  }
  if (json)
    std::printf(
        "{\"logs\": %d, \"seed\": %llu, \"estimator\": \"%s\", \"solve_every\": %d, "
        "\"conditions\": {",
        logs, (unsigned long long)seed, tracker ? "tracker" : "fit", solve_every);
  else
    std::printf("%-20s %6s %7s %13s %10s %14s %14s\n", "condition", "logs", "failed",
                "rms(err/crlb)", "coverage", "rms err", "rms crlb");
  for (int c = 0; c < kNumConditions; ++c) {
    const Tally& t = tally[c];
    const int ok = t.logs - t.failed;
    const double ratio = ok > 0 ? std::sqrt(t.sum_ratio2 / ok) : NAN;
    const double coverage = ok > 0 ? double(t.covered) / ok : NAN;
    const double rms_err = ok > 0 ? std::sqrt(t.sum_err2 / ok) : NAN;
    const double rms_crlb = ok > 0 ? std::sqrt(t.sum_crlb2 / ok) : NAN;
    if (json) {
      std::printf(
          "%s\"%s\": {\"logs\": %d, \"failed\": %d, \"rms_error_over_crlb\": %.4f, "
          "\"coverage_1sigma\": %.4f, \"rms_error_rad_per_s\": %.3g, \"rms_crlb_rad_per_s\": %.3g}",
          c ? ", " : "", kConditionNames[c], t.logs, t.failed, ratio, coverage, rms_err, rms_crlb);
    } else {
      std::printf("%-20s %6d %7d %13.3f %9.1f%% %14.3g %14.3g\n", kConditionNames[c], t.logs,
                  t.failed, ratio, 100 * coverage, rms_err, rms_crlb);
    }
  }
  if (json) std::printf("}}\n");
  if (per_log != nullptr && std::fclose(per_log) != 0) {
    std::fprintf(stderr, "bench_estimator_accuracy: --per-log: write failed\n");
    return 1;
  }
  return 0;
}
