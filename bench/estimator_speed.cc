// Speed of the online turntable tracker's Update: a 1 s window of 5 blocks
// at 30 Hz (150 samples), one new frame (5 samples) per call, warm-started,
// against the offline fit of the same window from scratch in the same run;
// with a solve on every update, every second and every third
// (TrackerOptions::solve_every).
//
//   build/bin/bench_estimator_speed --benchmark_repetitions=5
//   --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include "lynxstack/estimators/synthetic_log.h"
#include "lynxstack/estimators/turntable_fit.h"
#include "lynxstack/estimators/turntable_tracker.h"

namespace lynxstack::estimators {
namespace {

SyntheticLog Log() {
  SyntheticLogSpec spec;
  spec.truth.omega_rad_per_s = 0.5;
  spec.truth.height_m = 0.06;
  const double radii[] = {0.06, 0.07, 0.05, 0.065, 0.02};
  for (int i = 0; i < 5; ++i) {
    spec.truth.tracks.push_back(
        {BlockName(BlockKind::kDynamic, i + 1), radii[i], 1.2 * i, 0.3 * i});
  }
  spec.duration_s = 120.0;
  spec.rate_hz = 30.0;
  return MakeSyntheticLog(spec, 1);
}

// Arg: TrackerOptions::solve_every (1: a solve on every update).
void BM_TrackerUpdate_1sWindow_5Blocks_30Hz(benchmark::State& state) {
  const SyntheticLog log = Log();
  TrackerOptions options;
  options.solve_every = int(state.range(0));
  TurntableTracker tracker(options);
  std::size_t k = 0;
  const auto next_frame = [&] {
    std::vector<BlockSample> frame(log.samples.begin() + long(k),
                                   log.samples.begin() + long(k + 5));
    k += 5;
    if (k + 5 > log.samples.size()) k = 0;  // does not happen within the run
    return frame;
  };
  for (int i = 0; i < 60; ++i) tracker.Update(next_frame());  // fill the window
  int failures = 0;
  for (auto _ : state) {
    state.PauseTiming();
    const std::vector<BlockSample> frame = next_frame();
    state.ResumeTiming();
    failures += tracker.Update(frame) == TrackerStatus::kOk ? 0 : 1;
  }
  state.counters["samples_in_window"] = tracker.statistics().samples_in_window;
  state.counters["tracks"] = double(tracker.estimate().tracks.size());
  state.counters["steps"] =
      tracker.statistics().accepted_steps + tracker.statistics().rejected_steps;
  state.counters["failures"] = failures;
}
BENCHMARK(BM_TrackerUpdate_1sWindow_5Blocks_30Hz)->Arg(1)->Arg(2)->Arg(3)->Iterations(3000);

void BM_OfflineFit_Same1sWindow(benchmark::State& state) {
  const SyntheticLog log = Log();
  const std::vector<BlockSample> window(log.samples.begin(), log.samples.begin() + 155);
  for (auto _ : state) benchmark::DoNotOptimize(FitTurntable(window));
}
BENCHMARK(BM_OfflineFit_Same1sWindow);

}  // namespace
}  // namespace lynxstack::estimators

BENCHMARK_MAIN();
