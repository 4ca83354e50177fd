#pragma once

// What lynxstack's trajectory planners (interception.h, point_to_point.h)
// share: their statuses (returned, never thrown), the Hessian choice, and
// the limits, sample grid and solver settings of TrajectorySettings.

#include <string>

#include "lynxstack/core/lynx_model.h"

namespace lynxstack::ocp {

enum class PlanStatus {
  kSolved,
  kAcceptable,  // Ipopt's "solved to acceptable level"
  kNoStart,     // no reachable starting guess (the target out of reach)
  // Reachable, but the other arm's forecast occupancy leaves no start (or
  // no plan) clear of it: worth trying again once it has moved.
  kBlockedByOtherArm,
  kInfeasible,
  kIterationLimit,  // Ipopt's iteration limit, or the check pass still failing after
                    // max_refinements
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
  // Forward differences (step 1e-7): 22 evaluations, accurate to ~1e-7.
  kForwardDifferenceOfGradient,
  kLimitedMemory,  // Ipopt's L-BFGS
};

// What every trajectory problem of ocp/ shares: the joint limits beyond the
// model's, the sample grid and its check pass, the objective's effort
// weight, and the solver's settings.
struct TrajectorySettings {
  // Acceleration limits (rad/s^2). The course gives effort limits (10 N m),
  // not accelerations: these are what the course's PID can follow with its
  // effort limit on the arm's inertia (docs/ARCHITECTURE.md), capped at 20
  // rad/s^2 on the big joints, the rate at which the course's gripper still holds
  // a block (tests/sim, the velocity-limit swing).
  JointVector acceleration_limits = (JointVector() << 20, 20, 30, 50, 50).finished();
  double limit_margin = 0.02;  // sampled limits tightened by 2 %
  // The sampled inequalities start on a coarse grid (samples_per_segment
  // intervals per segment); each solution is checked on a fine one
  // (check_samples_per_segment, also the effort's quadrature), the fine
  // points that break a constraint by more than half its margin join the
  // grid and the problem is re-solved warm, at most max_refinements times.
  int samples_per_segment = 4;
  int check_samples_per_segment = 32;
  int max_refinements = 4;
  // Another arm's forecast occupancy (arm_occupancy.h), when a plan is
  // given one: every sampled point of the own arm (trajectory_nlp.h's
  // ClearancePoints, with their radii) stays this far from its capsules'
  // surfaces at the sample's time.
  double other_arm_clearance_m = 0.006;
  double effort_weight = 1e-3;  // objective: duration + weight * integral of |qdd|^2
  int max_iterations = 100;     // per Ipopt solve
  double tolerance = 1e-6;
  HessianMode hessian = HessianMode::kForwardDifferenceOfGradient;
  // Ipopt's print_level (0 to 12): 0 prints nothing; 5 prints each
  // iteration and, with it, Ipopt's timing statistics on stdout.
  int print_level = 0;

  bool IsValid(std::string* why) const;
};

// What one planning call did, whichever planner (as Ceres'
// Solver::Summary and Drake's IpoptSolverDetails tell it): the outcome,
// Ipopt's own return code of the last solve and its name, and the effort.
struct SolverSummary {
  PlanStatus status = PlanStatus::kInvalidInput;
  std::string message;  // why, when not ok()
  // Ipopt's SolverReturn of the last solve (its enum value) and its name
  // ("SUCCESS", "LOCAL_INFEASIBILITY", "RESTORATION_FAILURE", ...); -1 and
  // "" when Ipopt did not run (bad input, no start, or a point-to-point
  // move's closed form).
  int ipopt_status = -1;
  std::string ipopt_status_name;
  int iterations = 0;   // Ipopt iterations, summed over the refinements
  int refinements = 0;  // re-solves after a failed check (of the last start)
  double objective = 0.0;
  double constraint_violation = 0.0;  // of the last solution, on its own grid
  double solve_time_s = 0.0;          // wall time of the call

  bool ok() const { return status == PlanStatus::kSolved || status == PlanStatus::kAcceptable; }
  // One line: "solved (Ipopt SUCCESS): 7 iterations, 1 refinement, objective
  // 1.23, violation 0, 4.1 ms", and the message when not ok().
  std::string BriefReport() const;
};

}  // namespace lynxstack::ocp
