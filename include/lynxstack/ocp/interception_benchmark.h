#pragma once

// The interception benchmark (`lynxstack bench ocp`): seeded, realistic
// problems solved by lynxstack's Ipopt planner, cold and warm, and by NLopt's
// SLSQP on the same NLP from the same starting points, in one run. Wall
// times are measured (steady clock) as metrics only.

#include <cstdint>
#include <string>
#include <vector>

#include "lynxstack/core/random_stream.h"
#include "lynxstack/ocp/interception.h"
#include "lynxstack/ocp/planning.h"

namespace lynxstack::ocp {

struct Quantiles {
  double median = 0.0, p90 = 0.0, p99 = 0.0, max = 0.0;
};

struct SolverStats {
  int attempted = 0;
  int succeeded = 0;
  double success_rate = 0.0;  // over feasible problems
  Quantiles cold_ms;
  Quantiles warm_ms;              // Ipopt only (SLSQP has no warm start here)
  Quantiles iterations;           // Ipopt iterations or SLSQP objective evaluations
  Quantiles warm_iterations;      // Ipopt only
  double refined_fraction = 0.0;  // of successful cold solves, those the check pass refined
  // The successful solves' times the quantiles are of, in problem order.
  std::vector<double> cold_samples_ms, warm_samples_ms;
};

struct InterceptionBenchmarkResult {
  int problems = 0;
  int feasible = 0;  // solved by at least one solver
  int no_start = 0;  // no reachable top grasp within the horizon (not counted)
  SolverStats ipopt;
  SolverStats slsqp;
  int warm_succeeded = 0;
};

// A point-to-point solver's figures, with what its plans are: durations
// and how near they come to their constraints (measured 1 ms apart).
struct PointToPointSolverStats : SolverStats {
  Quantiles duration_s;  // t_end - t0 of the successful plans
  // Over the successful plans: the lowest gripper or wrist centre in a
  // transfer less clearance_z_m (negative: below it), and the gripper's
  // farthest from its vertical line in a lift or a descent.
  double least_clearance_m = 0.0;
  double widest_corridor_m = 0.0;
  int closed_form = 0;  // plans that were the closed form, Ipopt not run
};

// Point-to-point moves (point_to_point.h) between seeded gripper-down poses
// over red's static platforms, its goal and the turntable, from the same
// ends and start: Ipopt alone (closed_form_first off: the formulation before
// the closed form), the planner's default (the closed form, Ipopt when it
// fails), and SLSQP on the same NLP with the same check pass.
struct PointToPointBenchmarkResult {
  int problems = 0;
  int feasible = 0;  // solved by at least one solver
  int no_start =
      0;  // a place with no exact inverse kinematics in 20 tries, or no lift or hover point
  PointToPointSolverStats ipopt;        // cold only
  PointToPointSolverStats closed_form;  // closed form first
  PointToPointSolverStats slsqp;
  // Paired, over the problems both solved: the default's plan duration and
  // objective (the NLP's, on its own final grid) over Ipopt's.
  Quantiles duration_ratio, objective_ratio;
};

// The benchmarks' seeded problems (other_arm_benchmark.h draws the same):
// where a match leaves red's arm (at rest, or gripper down over its static
// platforms, its goal or the turntable), red's base frame;
JointVector BenchmarkStartConfiguration(const LynxModel& model, RandomStream& rng);
// a gripper-down pose over one of red's places (0 static A, 1 static B, 2
// goal: a block's centre up to 3 cm off the plate's centre; 3 over the
// turntable at 9 to 12 cm), any yaw, reachable exactly; false after 20
// tries;
bool BenchmarkPlace(const LynxModel& model, int place, RandomStream& rng, Eigen::Isometry3d* X);
// a turntable block's motion (0.3 to 1 rad/s, 1 to 8.5 cm out, any phase
// and yaw).
TurntableMotion BenchmarkBlockMotion(RandomStream& rng);
// The median, p90, p99 and max of v (the sample at floor(p (n - 1)) of the
// sorted v); zeros for an empty v.
Quantiles QuantilesOf(std::vector<double> v);

PointToPointBenchmarkResult RunPointToPointBenchmark(int problems, std::uint64_t seed,
                                                     const TrajectorySettings& settings = {});

InterceptionBenchmarkResult RunInterceptionBenchmark(int problems, std::uint64_t seed,
                                                     const InterceptionOptions& options = {});

}  // namespace lynxstack::ocp
