#include "lynxstack/ocp/planning.h"

#include <cstdio>
#include <string>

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
    case PlanStatus::kBlockedByOtherArm:
      return "blocked_by_other_arm";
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
      .AtLeast("effort_weight", effort_weight, 0.0)
      .AtLeast("other_arm_clearance_m", other_arm_clearance_m, 0.0)
      .AtLeast("print_level", print_level, 0)
      .AtMost("print_level", print_level, 12);
  return check.ok();
}

std::string SolverSummary::BriefReport() const {
  char effort[160];
  std::snprintf(effort, sizeof effort,
                ": %d iterations, %d refinements, objective %.6g, violation %.3g, %.1f ms",
                iterations, refinements, objective, constraint_violation, 1e3 * solve_time_s);
  std::string out = ToString(status);
  if (!ipopt_status_name.empty()) out += " (Ipopt " + ipopt_status_name + ")";
  out += effort;
  if (!ok() && !message.empty()) out += ": " + message;
  return out;
}

}  // namespace lynxstack::ocp
