#pragma once

// What lynxstack's trajectory planners (interception.h, point_to_point.h)
// share: their statuses (returned, never thrown) and the Hessian choice.

namespace lynxstack::ocp {

enum class PlanStatus {
  kSolved,
  kAcceptable,       // Ipopt's "solved to acceptable level"
  kNoStart,          // no reachable starting guess (the target out of reach)
  kInfeasible,
  kIterationLimit,   // Ipopt's iteration limit, or the check pass still failing after max_refinements
  kSolverError,
  kInvalidInput,
};

const char* ToString(PlanStatus status);

// The Hessian of the Lagrangian Ipopt is given.
enum class HessianMode {
  // Central differences (step 1e-5) of the exact gradient of the
  // Lagrangian, grad f + J^T lambda: 42 Jacobian evaluations per Hessian,
  // accurate to ~1e-9 relative; fewer linear solves per Ipopt iteration than
  // the quasi-Newton update (docs/BENCHMARKS.md: what each bought).
  kCentralDifferenceOfGradient,
  kLimitedMemory,  // Ipopt's L-BFGS
};


}  // namespace lynxstack::ocp
