#pragma once

// The interception benchmark (`lynxstack bench ocp`): seeded, realistic
// problems solved by lynxstack's Ipopt planner, cold and warm, and by NLopt's
// SLSQP on the same NLP from the same starting points, in one run. Wall
// times are measured (steady clock) as metrics only.

#include <cstdint>
#include <string>
#include <vector>

#include "lynxstack/ocp/interception.h"
#include "lynxstack/ocp/planning.h"

namespace lynxstack::ocp {

struct Quantiles {
  double median = 0.0, p90 = 0.0, p99 = 0.0;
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

// Point-to-point moves (point_to_point.h) between seeded gripper-down poses
// over red's static platforms, its goal and the turntable: Ipopt, and SLSQP
// on the same NLP from the same start with the same check pass.
struct PointToPointBenchmarkResult {
  int problems = 0;
  int feasible = 0;  // solved by at least one solver
  int no_start =
      0;  // a place with no exact inverse kinematics in 20 tries, or no lift or hover point
  SolverStats ipopt;  // cold only
  SolverStats slsqp;
};

PointToPointBenchmarkResult RunPointToPointBenchmark(int problems, std::uint64_t seed,
                                                     const TrajectorySettings& settings = {});

InterceptionBenchmarkResult RunInterceptionBenchmark(int problems, std::uint64_t seed,
                                                     const InterceptionOptions& options = {});

}  // namespace lynxstack::ocp
