#include "lynxstack/ocp/point_to_point.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

#include "ipopt_runner.h"
#include "lynxstack/core/forward_kinematics.h"
#include "lynxstack/core/inverse_kinematics.h"
#include "point_to_point_nlp.h"

namespace lynxstack::ocp {

using internal::kNumVariables;

namespace {

// Half the window a transfer's duration keeps about its start's when
// another arm is forecast.
constexpr double kDurationWindowS = 0.25;

}  // namespace

struct PointToPointPlanner::Impl {
  LynxModel model;
  PointToPointOptions options;
  internal::IpoptRunner runner;

  Impl(const LynxModel& m, const PointToPointOptions& o)
      : model(m), options(o), runner(o.trajectory) {}

  // Whether the plan keeps the own arm's points' radii from the other arm
  // (checked at 5 ms, trajectory_nlp.h); true without one.
  bool Clear(const PointToPointPlan& plan, const ArmOccupancy* other_arm) const {
    return !std::isfinite(internal::FirstOccupancyContact(model, model.gripper.command_max_mm,
                                                          other_arm, plan.t0_s, plan.t_end_s(),
                                                          [&plan](double t, JointVector* q) {
                                                            JointVector qd;
                                                            plan.Sample(t, q, &qd);
                                                          }));
  }

  PointToPointResult Plan(const JointVector& q0, const JointVector& qd0, double t0,
                          const Eigen::Isometry3d& X_BE_target, const ArmOccupancy* other_arm) {
    PointToPointResult result;
    std::string why;
    if (!options.IsValid(&why)) {
      result.message = "invalid options: " + why;
      return result;
    }
    if (!q0.allFinite() || !qd0.allFinite() || !std::isfinite(t0) ||
        !X_BE_target.matrix().allFinite()) {
      result.message = "arm state, time or target not finite";
      return result;
    }
    if (other_arm != nullptr && !other_arm->IsValid(&why)) {
      result.message = "the other arm's occupancy: " + why;
      return result;
    }
    if (other_arm != nullptr && other_arm->empty()) other_arm = nullptr;
    internal::PointToPointEnds ends;
    result.status = internal::MakePointToPointEnds(model, options, q0, qd0, t0, X_BE_target, &ends,
                                                   &result.message);
    if (!result.message.empty()) return result;
    JointVector q_l, q_h;
    if (!internal::LiftAndHoverConfigurations(model, ends, &q_l, &q_h)) {
      result.status = PlanStatus::kNoStart;
      result.message = "the lift or the hover point has no exact inverse kinematics";
      return result;
    }
    const internal::SampleGrid grid =
        internal::SampleGrid::Uniform(3, options.trajectory.samples_per_segment);
    if (options.closed_form_first) {
      const Eigen::VectorXd x = internal::PointToPointClosedForm(model, options, q_l, q_h);
      const internal::PointToPointNlp nlp(model, options, ends, grid, other_arm);
      if (internal::HoldsEverywhere(nlp, x, options.trajectory.tolerance,
                                    &result.constraint_violation) &&
          Clear(nlp.ToPlan(x), other_arm)) {
        result.status = PlanStatus::kSolved;
        result.closed_form = true;
        result.objective = nlp.Objective(x, nullptr);
        result.plan = nlp.ToPlan(x);
        return result;
      }
    }
    // Ipopt from the rest-to-rest transfer at 70 % of the limits; with
    // another arm, from it and from slower ones (waiting for the other arm
    // to pass), each solve's duration kept in a window about its start's
    // (interception.cc says why), the first start whose own trajectory
    // keeps clear first.
    std::vector<Eigen::VectorXd> starts = {internal::RestToRestTransfer(
        model, options, q_l, q_h, internal::kStartGuessFractionOfLimits)};
    if (other_arm != nullptr) {
      for (const double later : {0.4, 0.8, 1.2}) {
        Eigen::VectorXd x = starts.front();
        x[internal::kT] = std::min(options.max_transfer_duration_s, x[internal::kT] + later);
        starts.push_back(x);
      }
      std::stable_partition(starts.begin(), starts.end(), [&](const Eigen::VectorXd& x) {
        return Clear(internal::PointToPointNlp(model, options, ends, grid).ToPlan(x), other_arm);
      });
      starts.resize(2);
    }
    internal::RunOutcome run;
    PointToPointOptions windowed = options;
    for (const Eigen::VectorXd& x0 : starts) {
      internal::PrimalDual start;
      start.x = x0;
      if (other_arm != nullptr) {
        windowed.min_transfer_duration_s =
            std::max(options.min_transfer_duration_s, x0[internal::kT] - kDurationWindowS);
        windowed.max_transfer_duration_s =
            std::min(options.max_transfer_duration_s, x0[internal::kT] + kDurationWindowS);
      }
      const auto make =
          [&](const internal::SampleGrid& g) -> std::unique_ptr<internal::TrajectoryNlp> {
        return std::make_unique<internal::PointToPointNlp>(model, windowed, ends, g, other_arm);
      };
      const int iterations_so_far = run.iterations;
      run = runner.SolveRefined(make, grid, start);
      run.iterations += iterations_so_far;
      if (run.ok()) break;
    }
    internal::Summarise(run, &result);
    if (run.solution.x.size() == kNumVariables) {
      result.plan =
          internal::PointToPointNlp(model, windowed, ends, run.grid).ToPlan(run.solution.x);
    }
    if (run.ok() && !Clear(result.plan, other_arm)) {
      result.status = PlanStatus::kBlockedByOtherArm;
      result.message = "the plan would come within its radii of the other arm's forecast";
    }
    return result;
  }
};

PointToPointPlanner::PointToPointPlanner(const LynxModel& model, const PointToPointOptions& options)
    : impl_(std::make_unique<Impl>(model, options)) {}
PointToPointPlanner::~PointToPointPlanner() = default;

PointToPointResult PointToPointPlanner::Plan(const JointVector& q0, const JointVector& qd0,
                                             double t0_s, const Eigen::Isometry3d& X_BE_target,
                                             const ArmOccupancy* other_arm) {
  const auto start = std::chrono::steady_clock::now();
  PointToPointResult r = impl_->Plan(q0, qd0, t0_s, X_BE_target, other_arm);
  r.solve_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace lynxstack::ocp
