#pragma once

// Internal to lynxstack::ocp: Ipopt on a TrajectoryNlp (trajectory_nlp.h),
// and the check-and-refine loop both planners use. Ipopt's types stay in
// ipopt_runner.cc.

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>

#include "lynxstack/ocp/planning.h"
#include "trajectory_nlp.h"

namespace lynxstack::ocp::internal {

enum class RunStatus { kSolved, kAcceptable, kInfeasible, kIterationLimit, kSolverError };

// A primal-dual point: where a solve ended, or where the next starts.
struct PrimalDual {
  Eigen::VectorXd x, z_l, z_u, lambda;  // lambda empty: no multipliers (cold)
};

struct RunOutcome {
  RunStatus status = RunStatus::kSolverError;
  std::string message;
  PrimalDual solution;  // of the last solve (x set whenever Ipopt returned one)
  SampleGrid grid;      // the grid of the last solve
  int iterations = 0;   // summed over the solves
  int refinements = 0;
  double objective = 0.0;
  double constraint_violation = 0.0;
  int ipopt_status = -1;          // Ipopt's SolverReturn of the last solve (-1: none ran)
  std::string ipopt_status_name;  // and its name
  bool ok() const { return status == RunStatus::kSolved || status == RunStatus::kAcceptable; }
};

// The run in a planner's summary (everything but solve_time_s).
void Summarise(const RunOutcome& run, SolverSummary* summary);

// One IpoptApplication, reused across solves. Not thread-safe (MUMPS).
class IpoptRunner {
 public:
  explicit IpoptRunner(const TrajectorySettings& settings);
  ~IpoptRunner();
  IpoptRunner(const IpoptRunner&) = delete;
  IpoptRunner& operator=(const IpoptRunner&) = delete;

  bool initialised() const;

  // Solves make(grid) from start (warm when start.lambda fits), checks the
  // solution with Violations, and while it fails (at most max_refinements
  // times) adds the failing points to the grid and re-solves warm from the
  // solution, multipliers carried over by RowKey. ok() only if the last
  // solution passed the check. max_total_iterations > 0 bounds the Ipopt
  // iterations of all the solves together (each solve also at most the
  // settings' max_iterations); past it, kIterationLimit.
  RunOutcome SolveRefined(
      const std::function<std::unique_ptr<TrajectoryNlp>(const SampleGrid&)>& make, SampleGrid grid,
      const PrimalDual& start, int max_total_iterations = 0);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lynxstack::ocp::internal
