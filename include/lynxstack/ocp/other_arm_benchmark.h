#pragma once

// What keeping clear of the other arm costs the planners (`lynxstack bench
// ocp`): problems drawn as the interception and point-to-point benchmarks
// draw theirs (the same distributions, from a stream that also draws the
// other arm), each solved cold twice in one run, side by side in
// alternating order: alone, and with a forecast-like occupancy of blue's arm (two
// hypotheses, as the forecast usually keeps: the arm still where it is, and
// moving on at 1 rad/s towards another spot; its gripper down over the
// table or near it, within twice its radius of the axis, finger tips 20
// to 60 mm above the blocks; capsule radii grown by
// 5 cm/s up to 5 cm, the forecast's prior). Wall times are metrics only.

#include <cstdint>

#include "lynxstack/ocp/arm_occupancy.h"
#include "lynxstack/ocp/interception_benchmark.h"

namespace lynxstack::ocp {

struct OtherArmSolverStats {
  int attempted = 0;     // problems with a start
  int solved_alone = 0;  // without the other arm
  int solved_with = 0;   // with its occupancy
  int blocked = 0;       // kBlockedByOtherArm with it
  // Over the problems solved both ways: each one's time alone and with it,
  // and the paired ratio (with / alone).
  Quantiles alone_ms, with_ms, ratio;
  Quantiles alone_iterations, with_iterations;  // Ipopt's, summed over starts
};

struct OtherArmBenchmarkResult {
  int problems = 0;
  int capsules_per_step = 0, steps = 0;  // of the draws' occupancies
  int no_other_arm = 0;                  // draws with no occupancy (20 tries failed)
  OtherArmSolverStats interception;
  OtherArmSolverStats point_to_point;  // the planner's default (closed form first)
};

// Blue's arm, red's base frame: its occupancy over 3 s from t0 in 0.1 s
// steps, drawn from rng (see above); empty after 20 draws without two
// reachable spots.
ArmOccupancy BenchmarkOtherArm(const LynxModel& model, double t0_s, RandomStream& rng);

OtherArmBenchmarkResult RunOtherArmBenchmark(int problems, std::uint64_t seed,
                                             const InterceptionOptions& interception = {},
                                             const TrajectorySettings& point_to_point = {});

}  // namespace lynxstack::ocp
