#pragma once

// Internal to lynxstack::ocp: a trajectory NLP (trajectory_nlp.h) solved by
// NLopt's SLSQP, the benchmark's peer. Same NLP, same starting point, same
// derivatives.

#include <string>

#include <Eigen/Core>

#include "trajectory_nlp.h"

namespace lynxstack::ocp::internal {

struct SlsqpOutcome {
  bool success = false;     // NLopt converged and the constraints hold to `tolerance`
  int evaluations = 0;      // objective evaluations
  double violation = 0.0;   // max constraint violation at the result
  Eigen::VectorXd x;
  std::string message;
};

SlsqpOutcome SolveWithSlsqp(const TrajectoryNlp& nlp, const Eigen::VectorXd& x0, double tolerance,
                            int max_evaluations);

}  // namespace lynxstack::ocp::internal
