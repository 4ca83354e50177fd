#include "lynxstack/ocp/planning.h"

#include "lynxstack/core/field_check.h"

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
  FieldCheck check(why);
  check.AtLeast("samples_per_segment", samples_per_segment, 2)
      .AtLeast("check_samples_per_segment", check_samples_per_segment, samples_per_segment)
      .AtLeast("max_refinements", max_refinements, 0)
      .Greater("acceleration_limits (least)", acceleration_limits.minCoeff(), 0.0)
      .AtLeast("max_iterations", max_iterations, 1)
      .Greater("tolerance", tolerance, 0.0)
      .AtLeast("limit_margin", limit_margin, 0.0)
      .Below("limit_margin", limit_margin, 0.5)
      .AtLeast("effort_weight", effort_weight, 0.0);
  return check.ok();
}

}  // namespace lynxstack::ocp
