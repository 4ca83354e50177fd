#include "lynxstack/ocp/planning.h"

namespace lynxstack::ocp {

const char* ToString(PlanStatus status) {
  switch (status) {
    case PlanStatus::kSolved: return "solved";
    case PlanStatus::kAcceptable: return "acceptable";
    case PlanStatus::kNoStart: return "no_start";
    case PlanStatus::kInfeasible: return "infeasible";
    case PlanStatus::kIterationLimit: return "iteration_limit";
    case PlanStatus::kSolverError: return "solver_error";
    case PlanStatus::kInvalidInput: return "invalid_input";
  }
  return "unknown";
}

}  // namespace lynxstack::ocp
