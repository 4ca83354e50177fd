#pragma once

// Internal to lynxstack::ocp: a trajectory NLP (trajectory_nlp.h) solved by
// NLopt's SLSQP, the benchmark's peer. Same NLP, same starting point, same
// derivatives.

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>

#include "trajectory_nlp.h"

namespace lynxstack::ocp::internal {

struct SlsqpOutcome {
  bool success = false;    // NLopt converged and the constraints hold to `tolerance`
  int evaluations = 0;     // objective evaluations
  double violation = 0.0;  // max constraint violation at the result
  Eigen::VectorXd x;
  std::string message;
};

// SLSQP with the planners' check-and-refine pass (ipopt_runner.h): solves
// make(grid) from x0, and while the solution fails Violations (at most
// max_refinements times) re-solves on the refined grid from it.
struct SlsqpRefinedOutcome {
  bool success = false;    // the last solve succeeded and passed the check
  int evaluations = 0;     // objective evaluations, over all solves
  int failed_checks = 0;   // solutions the check pass refused
  Eigen::VectorXd x;       // the last solve's result, on
  SampleGrid grid;         // its grid,
  double violation = 0.0;  // with its max constraint violation there
};
SlsqpRefinedOutcome SolveWithSlsqpRefined(
    const std::function<std::unique_ptr<TrajectoryNlp>(const SampleGrid&)>& make, SampleGrid grid,
    Eigen::VectorXd x0, double tolerance, int max_refinements);

SlsqpOutcome SolveWithSlsqp(const TrajectoryNlp& nlp, const Eigen::VectorXd& x0, double tolerance,
                            int max_evaluations);

}  // namespace lynxstack::ocp::internal
