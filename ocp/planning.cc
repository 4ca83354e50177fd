#include "lynxstack/ocp/planning.h"

namespace lynxstack::ocp {

const char* ToString(PlanStatus status) {
  switch (status) {
    case PlanStatus::kSolved:
      return "solved";
    case PlanStatus::kAcceptable:
      return "acceptable";
    case PlanStatus::kNoStart:
      return "no_start";
    case PlanStatus::kInfeasible:
      return "infeasible";
    case PlanStatus::kIterationLimit:
      return "iteration_limit";
    case PlanStatus::kSolverError:
      return "solver_error";
    case PlanStatus::kInvalidInput:
      return "invalid_input";
  }
  return "unknown";
}

bool TrajectorySettings::IsValid(std::string* why) const {
  const auto fail = [why](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (samples_per_segment < 2 || check_samples_per_segment < samples_per_segment ||
      max_refinements < 0) {
    return fail("need 2 <= samples_per_segment <= check_samples_per_segment, max_refinements >= 0");
  }
  if (!(acceleration_limits.minCoeff() > 0) || max_iterations < 1 || !(tolerance > 0) ||
      !(limit_margin >= 0 && limit_margin < 0.5) || !(effort_weight >= 0)) {
    return fail(
        "acceleration limits > 0, iterations >= 1, tolerance > 0, margin in [0, 0.5), effort "
        "weight >= 0");
  }
  if (why) why->clear();
  return true;
}

}  // namespace lynxstack::ocp
