// The simulated course world's speed: a 60 s match with both arms idle and
// with both arms sweeping through their workspace, at the default physics
// settings (those the physical validation tests pass with), in one run; and
// the same two with sleeping off, for comparison.
//
//   build/bin/bench_sim --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
//
// Each iteration is one whole match (world construction and the 1 s of
// settling included); the counter real_time_factor is the simulated time
// (61 s) over the wall time.

#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>

#include "lynxstack/sim/course_sim.h"

namespace lynxstack::sim {
namespace {

// Joint set-points sweeping sinusoidally over most of each joint's range,
// at periods of 3 to 7 s, red and blue out of phase.
JointCommand Sweep(const LynxModel& model, double t, double phase) {
  JointCommand c;
  for (int j = 0; j < kNumArmJoints; ++j) {
    const JointLimit& l = model.limits[j];
    const double mid = 0.5 * (l.lower_rad + l.upper_rad), half = 0.4 * (l.upper_rad - l.lower_rad);
    c.q_ref[j] = mid + half * std::sin(2 * M_PI * t / (3.0 + j) + phase);
  }
  c.gripper_mm = 30.0 * std::sin(2 * M_PI * t / 2.0 + phase);
  return c;
}

void RunMatch(benchmark::State& state, bool sweeping, bool sleeping = true) {
  const LynxModel model = LynxModel::Al5d();
  double simulated_s = 0.0, wall_s = 0.0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    SimConfig config;
    config.seed = 7;
    config.physics.allow_sleeping = sleeping;
    CourseSim sim(config);
    while (!sim.match_over()) {
      if (sweeping) {
        sim.SetCommand(Team::kRed, Sweep(model, sim.time_s(), 0.0));
        sim.SetCommand(Team::kBlue, Sweep(model, sim.time_s(), M_PI));
      }
      sim.Step();
      benchmark::DoNotOptimize(sim.Observe(Team::kRed));
      benchmark::DoNotOptimize(sim.Observe(Team::kBlue));
    }
    wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    simulated_s += config.settle_time_s + sim.time_s();
  }
  state.counters["real_time_factor"] = simulated_s / wall_s;
}

void BM_Match60s_ArmsIdle(benchmark::State& state) { RunMatch(state, false); }
void BM_Match60s_ArmsSweeping(benchmark::State& state) { RunMatch(state, true); }
// For comparison, not a default: every body awake all match.
void BM_Match60s_ArmsIdle_NoSleeping(benchmark::State& state) { RunMatch(state, false, false); }
void BM_Match60s_ArmsSweeping_NoSleeping(benchmark::State& state) { RunMatch(state, true, false); }
BENCHMARK(BM_Match60s_ArmsIdle)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_Match60s_ArmsSweeping)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_Match60s_ArmsIdle_NoSleeping)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_Match60s_ArmsSweeping_NoSleeping)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
}  // namespace lynxstack::sim

BENCHMARK_MAIN();
