#include "lynxstack/estimators/turntable_tracker.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "lynxstack/core/random_stream.h"
#include "lynxstack/estimators/accuracy_logs.h"
#include "lynxstack/estimators/synthetic_log.h"

namespace lynxstack::estimators {
namespace {

SyntheticLogSpec Table(double omega) {
  SyntheticLogSpec spec;
  spec.truth.omega_rad_per_s = omega;
  spec.truth.center_m = {0.001, -0.002};
  spec.truth.height_m = 0.06;
  const double radii[] = {0.06, 0.07, 0.05, 0.065, 0.02};
  for (int i = 0; i < 5; ++i) {
    spec.truth.tracks.push_back(
        {BlockName(BlockKind::kDynamic, i + 1), radii[i], 1.2 * i, 0.3 * i});
  }
  spec.duration_s = 8.0;
  return spec;
}

// One block on a table turning at omega, picked up at removal_time_s.
SyntheticLogSpec OneBlockLeaving(double omega, double removal_time_s, double duration_s) {
  SyntheticLogSpec spec = Table(omega);
  spec.truth.tracks.resize(1);
  spec.removed_track = 0;
  spec.removal_time_s = removal_time_s;
  spec.duration_s = duration_s;
  return spec;
}

// Feeds a log to the tracker in 20 ms ticks, as the control loop would.
template <typename OnTick>
void Replay(const SyntheticLog& log, TurntableTracker& tracker, OnTick on_tick) {
  std::size_t k = 0;
  for (double t = 0.02; k < log.samples.size(); t += 0.02) {
    std::vector<BlockSample> batch;
    while (k < log.samples.size() && log.samples[k].capture_time_s <= t + 1e-9) {
      batch.push_back(log.samples[k++]);
    }
    const TrackerStatus status = tracker.Update(batch);
    on_tick(t, status);
  }
}

void TracksTheRateWithHonestUncertainty(int solve_every) {
  const SyntheticLogSpec spec = Table(0.7);
  const SyntheticLog log = MakeSyntheticLog(spec, 1);
  TrackerOptions options;
  options.solve_every = solve_every;
  TurntableTracker tracker(options);
  int ok = 0, within_2sigma = 0, predictions = 0, prediction_within_3sigma = 0;
  Replay(log, tracker, [&](double t, TrackerStatus status) {
    if (t < 1.0) return;  // the first window
    ASSERT_EQ(status, TrackerStatus::kOk) << t;
    ++ok;
    const double err = tracker.estimate().omega_rad_per_s - 0.7;
    within_2sigma += std::abs(err) <= 2 * tracker.omega_std_rad_per_s() ? 1 : 0;
    // Predict block 1 half a second ahead: the x error against its sigma.
    const std::optional<PredictedPose> p = tracker.Predict("cube_dynamic1", t + 0.5);
    ASSERT_TRUE(p.has_value());
    const Eigen::Vector3d truth = spec.truth.Position(spec.truth.tracks[0], t + 0.5);
    ++predictions;
    prediction_within_3sigma +=
        std::abs(p->p_W.x() - truth.x()) <= 3 * std::sqrt(p->covariance(0, 0)) ? 1 : 0;
  });
  EXPECT_GT(ok, 300);
  // Successive windows overlap, so these are not independent; the bounds
  // are loose versions of 95 % and 99.7 %.
  EXPECT_GT(double(within_2sigma) / ok, 0.85);
  EXPECT_GT(double(prediction_within_3sigma) / predictions, 0.95);
  EXPECT_LT(tracker.omega_std_rad_per_s(), 0.01);
}

// With a solve on every update and on every third (the estimate standing
// between solves: issue 25's cheaper tracker), the same bounds.
TEST(TurntableTracker, TracksTheRateWithHonestUncertainty) {
  for (const int solve_every : {1, 3}) {
    SCOPED_TRACE("solve_every " + std::to_string(solve_every));
    TracksTheRateWithHonestUncertainty(solve_every);
  }
}

TEST(TurntableTracker, SolvesOnEveryNthUpdate) {
  const SyntheticLog log = MakeSyntheticLog(Table(0.7), 2);
  TrackerOptions options;
  options.solve_every = 3;
  TurntableTracker tracker(options);
  int solved = 0, updates = 0;
  Replay(log, tracker, [&](double t, TrackerStatus) {
    if (t < 1.0) return;
    ++updates;
    solved += tracker.statistics().solved_last_update ? 1 : 0;
  });
  // An Update each 20 ms tick (Replay), a solve on every third.
  EXPECT_NEAR(double(solved) / updates, 1.0 / 3.0, 0.02) << solved << " of " << updates;
}

// A solve takes at most steps_per_solve accepted steps and at most 8
// rejected ones; one that moved the estimate took a step (or found it
// converged: then none); an update that did not solve leaves the counts of
// the last solve. Over an 8 s log with 10 % outliers, most solves take every
// step they may.
TEST(TurntableTracker, CountsTheAcceptedAndRejectedStepsOfASolve) {
  SyntheticLogSpec spec = Table(0.7);
  spec.outlier_fraction = 0.1;
  const SyntheticLog log = MakeSyntheticLog(spec, 4);
  TrackerOptions options;
  options.steps_per_solve = 2;
  options.solve_every = 1;
  TurntableTracker tracker(options);
  int solves = 0, full = 0;
  Replay(log, tracker, [&](double t, TrackerStatus) {
    const TrackerStatistics& s = tracker.statistics();
    if (t < 1.0 || !s.solved_last_update) return;
    ++solves;
    EXPECT_LE(s.accepted_steps, 2) << t;
    EXPECT_LE(s.rejected_steps, 8) << t;
    full += s.accepted_steps == 2 ? 1 : 0;
  });
  EXPECT_GT(solves, 300);
  EXPECT_GT(full, solves / 2) << full << " of " << solves;
  EXPECT_NE(tracker.BriefReport().find(" steps ("), std::string::npos) << tracker.BriefReport();
}

// Over 1000 seeded logs of bench_estimator_accuracy's draw (accuracy_logs.h),
// 1 to 4 s long (the bench's go to 10), alternately with 10 % outliers and
// with a block lifted off, fed a frame at a time: at its last solve the
// tracker is within 6 bounds of the truth (the Cramer-Rao bound of the
// inlier samples its window held then). The error over the bound is near
// standard normal (the bench's RMS ratio is 0.99), whose largest of 1000
// draws is about 3.3; the failures this guards against were at 20 bounds.
// Each solve once was one Ceres iteration, rejected steps included: a
// rejected full step left the estimate standing, and the next solve was
// rejected again (a log stood still at 21 bounds off); and after a drop the
// rolled-back estimate got one step to catch up with the window (20 bounds
// off): 6 of these 1000 logs failed so (3000 pass now).
TEST(TurntableTracker, KeepsUpWithTheDataOverSeededLogs) {
  RandomStream rng(25);
  for (int k = 0; k < 1000; ++k) {
    SCOPED_TRACE("log " + std::to_string(k));
    const SyntheticLogSpec spec = DrawAccuracyLogSpec(
        rng, k % 2 == 0 ? LogCondition::kOutliers : LogCondition::kBlockRemoved, 4.0);
    const SyntheticLog log = MakeSyntheticLog(spec, rng.UniformIndex(1ull << 62));
    TrackerOptions options;
    options.fit.position_sigma_m = spec.position_sigma_m;
    options.fit.yaw_sigma_rad = spec.yaw_sigma_rad;
    options.solve_every = 3;
    const TrackedLog tracked = TrackFrameByFrame(log, options);
    ASSERT_TRUE(tracked.solved);
    const double bound = OmegaBoundOverSeenTracks(
        spec, OracleSamples(spec, log, tracked.solved_at_s - options.window_s, tracked.solved_at_s),
        options.fit);
    EXPECT_LT(std::abs(tracked.omega_hat_rad_per_s - spec.truth.omega_rad_per_s), 6 * bound);
  }
}

TEST(TurntableTracker, GatesOutliersAndDropsABlockThatLeaves) {
  SyntheticLogSpec spec = Table(0.5);
  spec.outlier_fraction = 0.1;
  spec.removed_track = 1;
  spec.removal_time_s = 5.0;
  const SyntheticLog log = MakeSyntheticLog(spec, 2);
  TurntableTracker tracker;
  int rejected = 0;
  double max_err = 0.0;
  Replay(log, tracker, [&](double t, TrackerStatus status) {
    rejected += tracker.statistics().rejected_last_update;
    if (t > 2.0 && status == TrackerStatus::kOk) {
      max_err = std::max(max_err, std::abs(tracker.estimate().omega_rad_per_s - 0.5));
    }
  });
  EXPECT_GT(rejected, 0);
  EXPECT_LT(max_err, 0.02);
  ASSERT_EQ(tracker.statistics().dropped_blocks.size(), 1u);
  EXPECT_EQ(tracker.statistics().dropped_blocks[0], "cube_dynamic2");
  EXPECT_FALSE(tracker.Predict("cube_dynamic2", 8.0).has_value());
  // Its one-line report: what it tracks and the rate, and what it dropped.
  const std::string report = tracker.BriefReport();
  EXPECT_EQ(report.rfind("4 blocks tracked: omega 0.5", 0), 0u) << report;
  EXPECT_NE(report.find("; dropped cube_dynamic2"), std::string::npos) << report;
  EXPECT_EQ(TurntableTracker().BriefReport(), "no estimate yet");
  EXPECT_TRUE(tracker.Predict("cube_dynamic1", 8.0).has_value());
}

// The last tracked block lifted off (its track dropped), then a block set
// onto the table (knocked on, or put back): it is tracked again under the
// rate and centre the table had. No tracked block in the window must not
// stop the tracker for good.
TEST(TurntableTracker, AdoptsABlockAfterTheLastOneLeft) {
  const SyntheticLogSpec before = OneBlockLeaving(0.6, 3.0, 4.5);
  SyntheticLogSpec after = Table(0.6);
  after.truth.tracks = {after.truth.tracks[1]};
  after.t_start_s = 5.0;
  after.duration_s = 4.0;
  SyntheticLog log = MakeSyntheticLog(before, 4);
  for (const BlockSample& s : MakeSyntheticLog(after, 5).samples) log.samples.push_back(s);
  TurntableTracker tracker;
  int predicted = 0;
  double max_error_m = 0.0;
  Replay(log, tracker, [&](double t, TrackerStatus status) {
    if (t == 4.0) {
      ASSERT_EQ(tracker.statistics().dropped_blocks.size(), 1u);
      EXPECT_TRUE(tracker.estimate().tracks.empty());
    }
    if (t < 6.5) return;
    EXPECT_EQ(status, TrackerStatus::kOk) << t;
    const std::optional<PredictedPose> p = tracker.Predict("cube_dynamic2", t + 0.5);
    ASSERT_TRUE(p.has_value()) << t;
    ++predicted;
    const Eigen::Vector3d truth = after.truth.Position(after.truth.tracks[0], t + 0.5);
    max_error_m = std::max(max_error_m, (p->p_W - truth).norm());
  });
  EXPECT_GT(predicted, 100);
  // 1 mm noise at 30 Hz over a 1 s window: the half-second prediction is
  // good to a few millimetres; a block not adopted, or adopted at a wrong
  // phase, is centimetres off.
  EXPECT_LT(max_error_m, 0.005);
  EXPECT_NEAR(tracker.estimate().omega_rad_per_s, 0.6, 0.02);
}

// The last tracked block gripped (dragged at half the table's rate for
// 0.4 s), then lifted: one warm step a tick follows it, so the
// rate is dragged far off before the gate drops the track. With no block
// left the tracker must hold the rate it had before the grip, with a
// finite standard deviation that covers its error.
TEST(TurntableTracker, HoldsTheLastGoodRateWhenTheLastBlockLeaves) {
  SyntheticLogSpec spec = OneBlockLeaving(0.5, 4.0, 6.0);
  spec.removal_drag_s = 0.4;
  const SyntheticLog log = MakeSyntheticLog(spec, 6);
  TurntableTracker tracker;
  double worst_dragged = 0.0, std_before = 0.0;
  Replay(log, tracker, [&](double t, TrackerStatus) {
    if (t > 3.9 && t < 4.0) std_before = tracker.omega_std_rad_per_s();
    if (t > 4.0 && !tracker.estimate().tracks.empty()) {
      worst_dragged = std::max(worst_dragged, std::abs(tracker.estimate().omega_rad_per_s - 0.5));
    }
  });
  ASSERT_EQ(tracker.statistics().dropped_blocks.size(), 1u);
  ASSERT_TRUE(tracker.estimate().tracks.empty());
  // The drag is the test's premise: beyond 2 sigma before the drop (the
  // estimate that took the drop's samples would keep that error for good).
  EXPECT_GT(worst_dragged, 2 * std_before);
  const double held_std = tracker.omega_std_rad_per_s();
  const double held_error = std::abs(tracker.estimate().omega_rad_per_s - 0.5);
  ASSERT_TRUE(std::isfinite(held_std));
  EXPECT_LT(held_std, 2 * std_before);
  EXPECT_LT(held_error, 2 * held_std);
  EXPECT_LT(held_error, 0.5 * worst_dragged);
  // From samples before the grip (the first rejected sample comes after
  // it), a window before the reject run.
  EXPECT_LE(tracker.statistics().rate_held_from_s, 4.0);
  EXPECT_NE(tracker.BriefReport().find("rate held from t = "), std::string::npos)
      << tracker.BriefReport();
}

TEST(TurntableTracker, FixedCentreAndBadSamples) {
  const SyntheticLogSpec spec = Table(0.4);
  const SyntheticLog log = MakeSyntheticLog(spec, 3);
  TrackerOptions options;
  options.fit.fixed_center_m = spec.truth.center_m;
  TurntableTracker tracker(options);
  Replay(log, tracker, [](double, TrackerStatus) {});
  ASSERT_TRUE(tracker.has_estimate());
  EXPECT_EQ(tracker.estimate().center_m, spec.truth.center_m);
  EXPECT_NEAR(tracker.estimate().omega_rad_per_s, 0.4, 5 * tracker.omega_std_rad_per_s());
  BlockSample bad = log.samples.back();
  bad.X_WB.translation().x() = std::nan("");
  EXPECT_EQ(tracker.Update({bad}), TrackerStatus::kInvalidInput);
  EXPECT_TRUE(std::isfinite(tracker.estimate().omega_rad_per_s));
  EXPECT_FALSE(tracker.Predict("cube_dynamic1", std::nan("")).has_value());
  TurntableTracker waiting;
  EXPECT_EQ(waiting.Update({log.samples[0]}), TrackerStatus::kWaiting);
  EXPECT_FALSE(waiting.Predict("cube_dynamic1", 0.0).has_value());
}
}  // namespace
}  // namespace lynxstack::estimators

namespace lynxstack::estimators {
namespace {

// A camera five times noisier than the tracker assumes (5 mm per axis
// against 1 mm): every sample lies beyond the fit's 5-sigma threshold, so
// the first fit fails on outliers; the tracker then widens its sigma until
// the data fit, and tracks the rate with an uncertainty that covers its
// error. At the assumed noise its sigma stays as given.
TEST(TurntableTracker, WidensItsSigmaWhenTheDataRefuteIt) {
  for (const double sigma : {0.001, 0.005}) {
    SyntheticLogSpec spec = Table(0.6);
    spec.position_sigma_m = sigma;
    const SyntheticLog log = MakeSyntheticLog(spec, 11);
    TurntableTracker tracker;
    Replay(log, tracker, [](double, TrackerStatus) {});
    ASSERT_TRUE(tracker.has_estimate()) << sigma;
    if (sigma == 0.001) {
      EXPECT_EQ(tracker.position_sigma_m(), 0.001);
    } else {
      EXPECT_GE(tracker.position_sigma_m(), 0.004);
      EXPECT_LE(tracker.position_sigma_m(), 0.008);
    }
    const double error = tracker.estimate().omega_rad_per_s - 0.6;
    EXPECT_LT(std::abs(error), 4 * tracker.omega_std_rad_per_s() + 1e-4) << sigma;
    EXPECT_LT(std::abs(error), 0.03) << sigma;
  }
}

// Two statics at rest on a platform beside the table, seen through 5 mm
// of noise, for 2 s before the table's blocks come into view: at a widened
// sigma their scatter can pass the motion test, and two points at rest fit
// a circle of any size at a rate of zero (under the noise fault, match
// seed 2 alone, a 33 m circle; the five turntable blocks were never
// adopted against it and not one was taken). No track may lie beyond the
// table: over 4 seeded logs the statics are never tracked and the rate is
// found; without the bound they are tracked in 2 of them (6 of 20 over 6 s).
TEST(TurntableTracker, NeverTracksBlocksBeyondTheTable) {
  const auto run = [](std::uint64_t seed, double max_radius, bool* static_tracked) {
    SyntheticLogSpec spec = Table(0.5);
    spec.position_sigma_m = 0.005;
    spec.duration_s = 4.0;
    SyntheticLog log = MakeSyntheticLog(spec, seed);
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0.0, 0.005);
    const Eigen::Vector2d statics[] = {{-0.080, 0.277}, {-0.067, 0.233}};
    // The table's blocks come into view 2 s after the statics.
    std::vector<BlockSample> samples;
    for (const BlockSample& s : log.samples) {
      if (s.capture_time_s >= 2.0) samples.push_back(s);
    }
    for (double t = 0.0; t < spec.duration_s; t += 1.0 / 30.0) {
      for (int k = 0; k < 2; ++k) {
        BlockSample s;
        s.name = BlockName(BlockKind::kStatic, 2 * k + 1);
        s.capture_time_s = t;
        s.X_WB = Eigen::Isometry3d::Identity();
        s.X_WB.translation() = Eigen::Vector3d(statics[k].x() + noise(rng),
                                               statics[k].y() + noise(rng), 0.01 + noise(rng));
        samples.push_back(s);
      }
    }
    std::stable_sort(samples.begin(), samples.end(),
                     [](const BlockSample& a, const BlockSample& b) {
                       return a.capture_time_s < b.capture_time_s;
                     });
    log.samples = samples;
    TrackerOptions options;
    options.max_track_radius_m = max_radius;
    TurntableTracker tracker(options);
    *static_tracked = false;
    Replay(log, tracker, [&](double, TrackerStatus) {
      for (const BlockTrack& track : tracker.estimate().tracks) {
        *static_tracked |= track.name.find("static") != std::string::npos;
      }
    });
    return tracker;
  };
  int unbounded_failures = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    bool static_tracked = false;
    const TurntableTracker tracker =
        run(seed, TrackerOptions{}.max_track_radius_m, &static_tracked);
    EXPECT_FALSE(static_tracked) << "seed " << seed;
    ASSERT_TRUE(tracker.has_estimate()) << "seed " << seed;
    EXPECT_NEAR(tracker.estimate().omega_rad_per_s, 0.5, 0.05) << "seed " << seed;
    run(seed, 1e9, &static_tracked);
    unbounded_failures += static_tracked ? 1 : 0;
  }
  EXPECT_GE(unbounded_failures, 2);
}

}  // namespace
}  // namespace lynxstack::estimators
