#include "lynxstack/ocp/point_to_point.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "ipopt_runner.h"
#include "lynxstack/core/forward_kinematics.h"
#include "lynxstack/core/inverse_kinematics.h"
#include "point_to_point_nlp.h"

namespace lynxstack::ocp {

using internal::kNumVariables;

struct PointToPointPlanner::Impl {
  LynxModel model;
  PointToPointOptions options;
  internal::IpoptRunner runner;

  Impl(const LynxModel& m, const PointToPointOptions& o)
      : model(m), options(o), runner(o.trajectory) {}

  PointToPointResult Plan(const JointVector& q0, const JointVector& qd0, double t0,
                          const Eigen::Isometry3d& X_BE_target) {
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
      const internal::PointToPointNlp nlp(model, options, ends, grid);
      if (internal::HoldsEverywhere(nlp, x, options.trajectory.tolerance,
                                    &result.constraint_violation)) {
        result.status = PlanStatus::kSolved;
        result.closed_form = true;
        result.objective = nlp.Objective(x, nullptr);
        result.plan = nlp.ToPlan(x);
        return result;
      }
    }
    internal::PrimalDual start;
    start.x = internal::RestToRestTransfer(model, options, q_l, q_h,
                                           internal::kStartGuessFractionOfLimits);
    const auto make =
        [&](const internal::SampleGrid& g) -> std::unique_ptr<internal::TrajectoryNlp> {
      return std::make_unique<internal::PointToPointNlp>(model, options, ends, g);
    };
    const internal::RunOutcome run = runner.SolveRefined(make, grid, start);
    internal::Summarise(run, &result);
    if (run.solution.x.size() == kNumVariables) {
      result.plan =
          internal::PointToPointNlp(model, options, ends, run.grid).ToPlan(run.solution.x);
    }
    return result;
  }
};

PointToPointPlanner::PointToPointPlanner(const LynxModel& model, const PointToPointOptions& options)
    : impl_(std::make_unique<Impl>(model, options)) {}
PointToPointPlanner::~PointToPointPlanner() = default;

PointToPointResult PointToPointPlanner::Plan(const JointVector& q0, const JointVector& qd0,
                                             double t0_s, const Eigen::Isometry3d& X_BE_target) {
  const auto start = std::chrono::steady_clock::now();
  PointToPointResult r = impl_->Plan(q0, qd0, t0_s, X_BE_target);
  r.solve_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace lynxstack::ocp
