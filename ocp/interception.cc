#include "lynxstack/ocp/interception.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>

#include "finger_clearance.h"
#include "interception_nlp.h"
#include "ipopt_runner.h"
#include "lynxstack/core/forward_kinematics.h"

namespace lynxstack::ocp {

using internal::InterceptionNlp;
using internal::kNumVariables;
using internal::kT;

namespace {
// Half the window an approach's duration keeps about its start's when
// another arm is forecast (below): the cold starts' durations are then
// 0.1 s apart, a clear grasp window among them.
constexpr double kDurationWindowS = 0.15;
}  // namespace

struct InterceptionPlanner::Impl {
  LynxModel model;
  InterceptionOptions options;
  internal::IpoptRunner runner;
  // The last solution, for warm starts.
  bool has_last = false;
  bool last_free = false;  // solved without another arm's rows
  double last_t0 = 0.0;
  int last_face = 0;
  internal::SampleGrid last_grid;
  internal::PrimalDual last;

  Impl(const LynxModel& m, const InterceptionOptions& o)
      : model(m), options(o), runner(o.trajectory) {}

  // With another arm's occupancy, the plan without its rows first when its
  // soonest grasp window is clear anyway (the cold start the rows would
  // take is the one without them), or when re-planning such a plan: it is
  // kept if it passes the exact check at 5 ms with the rows' whole
  // other_arm_clearance_m (stricter than the check a plan with the rows
  // passes; cheaper, and Ipopt fails among rows where there is nothing to
  // avoid). Otherwise the plan with them, from the state before the free
  // try; a re-plan whose last plan was free is then planned cold, over
  // every face (measured so: docs/notes/issue-36.md, 2026-12-24; a warm
  // re-plan from the last good plan instead lost a tuning game).
  InterceptionResult Solve(const JointVector& q0, const JointVector& qd0, double t0,
                           const BlockMotion& block, const std::vector<const BlockMotion*>& others,
                           const ArmOccupancy* other_arm, bool warm,
                           unsigned face_mask = kAllFaces) {
    const bool occupied = other_arm != nullptr && !other_arm->empty();
    if (!occupied || !other_arm->IsValid(nullptr) ||
        !FreeFirst(q0, qd0, t0, block, others, *other_arm, warm, face_mask)) {
      return SolveOnce(q0, qd0, t0, block, others, other_arm, warm, face_mask);
    }
    const bool had_last = has_last, had_free = last_free;
    const double had_t0 = last_t0;
    const int had_face = last_face;
    const internal::SampleGrid had_grid = last_grid;
    const internal::PrimalDual had = last;
    InterceptionResult free = SolveOnce(q0, qd0, t0, block, others, nullptr, warm, face_mask);
    if (free.ok() && !std::isfinite(FirstArmContactS(
                         model, *other_arm, free.plan.t0_s, free.plan.t_end_s(),
                         [&free](double t) {
                           JointVector q, qd;
                           free.plan.Sample(t, &q, &qd);
                           return q;
                         },
                         options.trajectory.other_arm_clearance_m, options.approach_gripper_mm))) {
      return free;
    }
    has_last = had_last;
    last_free = had_free;
    last_t0 = had_t0;
    last_face = had_face;
    last_grid = had_grid;
    last = had;
    InterceptionResult r =
        SolveOnce(q0, qd0, t0, block, others, other_arm, warm && !had_free, face_mask);
    r.iterations += free.iterations;
    r.cold_starts += free.cold_starts;
    return r;
  }

  // Whether to try the plan without the rows first (above).
  bool FreeFirst(const JointVector& q0, const JointVector& qd0, double t0, const BlockMotion& block,
                 const std::vector<const BlockMotion*>& others, const ArmOccupancy& other_arm,
                 bool warm, unsigned face_mask) const {
    if (warm && has_last) return last_free;
    Eigen::VectorXd x_free(kNumVariables), x_clear(kNumVariables);
    int face_free = 0, face_clear = 0;
    bool blocked = false;
    if (!internal::ColdStartGuess(model, options, q0, t0, block, others, &x_free, &face_free, 0,
                                  face_mask, nullptr, nullptr, qd0) ||
        !internal::ColdStartGuess(model, options, q0, t0, block, others, &x_clear, &face_clear, 0,
                                  face_mask, &other_arm, &blocked, qd0)) {
      return false;
    }
    return face_free == face_clear && x_free == x_clear;
  }

  InterceptionResult SolveOnce(const JointVector& q0, const JointVector& qd0, double t0,
                               const BlockMotion& block,
                               const std::vector<const BlockMotion*>& others,
                               const ArmOccupancy* other_arm, bool warm, unsigned face_mask) {
    InterceptionResult result;
    std::string why;
    if (!options.IsValid(&why)) {
      result.message = "invalid options: " + why;
      return result;
    }
    if (!q0.allFinite() || !qd0.allFinite() || !std::isfinite(t0)) {
      result.message = "arm state or time not finite";
      return result;
    }
    // A prediction with a NaN in it (a broken estimate) is no target: say so
    // rather than find no start for it.
    const double t_last = t0 + options.max_approach_duration_s + options.descent_duration_s +
                          options.co_move_duration_s;
    const auto finite = [&](const BlockMotion& b) {
      for (const double t : {t0, t_last}) {
        if (!b.Position(t).allFinite() || !b.Velocity(t).allFinite() ||
            !b.Acceleration(t).allFinite() || !std::isfinite(b.Yaw(t)) ||
            !std::isfinite(b.YawRate(t)) || !std::isfinite(b.YawAcceleration(t))) {
          return false;
        }
      }
      return true;
    };
    if (!finite(block)) {
      result.message = "the block's motion is not finite";
      return result;
    }
    for (const BlockMotion* other : others) {
      if (other == nullptr || !finite(*other)) {
        result.message = "a neighbour's motion is missing or not finite";
        return result;
      }
    }
    if (other_arm != nullptr && !other_arm->IsValid(&why)) {
      result.message = "the other arm's occupancy: " + why;
      return result;
    }
    if (!runner.initialised()) {
      result.status = InterceptionStatus::kSolverError;
      result.message = "Ipopt failed to initialise";
      return result;
    }
    const bool use_warm = warm && has_last;
    internal::RunOutcome run;
    int face = 0;
    // A cold plan that fails is retried from the next plausible approach
    // duration (ColdStartGuess's skip), up to cold_start_retries times, each
    // start with cold_start_max_iterations; a warm re-plan that fails (or
    // spends replan_max_iterations) returns its status (the caller keeps
    // the last good plan).
    // With another arm, one retry at most: its starts are screened for a
    // clear window already, and a start that fails among its rows costs
    // the most (restoration phases of up to 40 iterations).
    const int retries = other_arm != nullptr && !other_arm->empty()
                            ? std::min(options.cold_start_retries, 1)
                            : options.cold_start_retries;
    for (int attempt = 0; attempt <= (use_warm ? 0 : retries); ++attempt) {
      internal::PrimalDual start;
      if (use_warm) {
        // Shift in time: the approach point keeps its absolute time.
        start = last;
        start.x[kT] = std::max(options.min_approach_duration_s, last.x[kT] - (t0 - last_t0));
        face = last_face;
      } else {
        start.x.resize(kNumVariables);
        bool blocked = false;
        if (!internal::ColdStartGuess(model, options, q0, t0, block, others, &start.x, &face,
                                      attempt, face_mask, other_arm, &blocked, qd0)) {
          if (attempt > 0) break;  // keep the failed run's status
          result.status =
              blocked ? InterceptionStatus::kBlockedByOtherArm : InterceptionStatus::kNoStart;
          result.message =
              std::string("no top grasp of the block is reachable within the horizon") +
              (others.empty() ? "" : " with the open fingers clear of the other blocks") +
              (other_arm != nullptr && !other_arm->empty()
                   ? " in a window clear of the other arm's forecast"
                   : "");
          return result;
        }
      }
      // The grid: the last solve's for a re-plan (its multipliers fit it),
      // the coarse one otherwise.
      const internal::SampleGrid grid =
          use_warm ? last_grid
                   : internal::SampleGrid::Uniform(2, options.trajectory.samples_per_segment);
      // With another arm, the approach's duration stays in a window about
      // the start's: the arm's occupancy splits the durations into windows
      // (before it passes, after it), and the soonest-interception
      // objective would pull a solve from one window through the other
      // arm into the next, where Ipopt ends locally infeasible.
      InterceptionOptions windowed = options;
      if (other_arm != nullptr && !other_arm->empty()) {
        windowed.min_approach_duration_s =
            std::max(options.min_approach_duration_s, start.x[kT] - kDurationWindowS);
        windowed.max_approach_duration_s =
            std::min(options.max_approach_duration_s, start.x[kT] + kDurationWindowS);
      }
      const auto make =
          [&](const internal::SampleGrid& g) -> std::unique_ptr<internal::TrajectoryNlp> {
        return std::make_unique<InterceptionNlp>(model, windowed, q0, qd0, t0, block, face, g,
                                                 other_arm);
      };
      const int iterations_so_far = run.iterations;
      run = runner.SolveRefined(
          make, grid, start,
          use_warm ? options.replan_max_iterations : options.cold_start_max_iterations);
      run.iterations += iterations_so_far;
      if (!use_warm) result.cold_starts = attempt + 1;
      if (run.ok()) break;
    }
    internal::Summarise(run, &result);
    result.grid_points = run.grid.points();
    if (run.solution.x.size() == kNumVariables) {
      result.plan = InterceptionNlp(model, options, q0, qd0, t0, block, face, run.grid)
                        .ToPlan(run.solution.x);
    }
    // The fingers, open, clear the other blocks from the approach point to
    // the end of the co-moving phase (checked on the plan at 10 ms).
    if (run.ok() && !others.empty()) {
      for (double t = result.plan.t_approach_s(); t <= result.plan.t_end_s(); t += 0.01) {
        JointVector q, qd;
        result.plan.Sample(t, &q, &qd);
        const Eigen::Isometry3d X = EndEffectorPose(model, q);
        const double psi = std::atan2(X.linear()(1, 0), X.linear()(0, 0));
        if (internal::ClearanceToOthers(
                model.gripper, model.gripper.HalfOpeningM(options.approach_gripper_mm),
                X.translation(), psi, others, t) < kFingerClearanceMarginM) {
          result.status = InterceptionStatus::kInfeasible;
          result.message = "the open fingers would touch another block at t = " + std::to_string(t);
          return result;
        }
      }
    }
    // The other arm's occupancy is kept between the samples too: checked on
    // the whole plan, co-moving included, at 5 ms (the samples keep the
    // clearance; here the plan may use it all, not more).
    if (run.ok() && other_arm != nullptr && !other_arm->empty()) {
      const double t_miss = internal::FirstOccupancyContact(
          model, options.approach_gripper_mm, other_arm, result.plan.t0_s, result.plan.t_end_s(),
          [&](double t, JointVector* q) {
            JointVector qd;
            result.plan.Sample(t, q, &qd);
          });
      if (std::isfinite(t_miss)) {
        result.status = InterceptionStatus::kBlockedByOtherArm;
        result.message =
            "the plan would come within its radii of the other arm's forecast at t = " +
            std::to_string(t_miss);
        return result;
      }
    }
    if (run.ok()) {
      has_last = true;
      last_free = other_arm == nullptr || other_arm->empty();
      last_t0 = t0;
      last_face = face;
      last_grid = run.grid;
      last = run.solution;
    }
    return result;
  }
};

InterceptionPlanner::InterceptionPlanner(const LynxModel& model, const InterceptionOptions& options)
    : impl_(std::make_unique<Impl>(model, options)) {}
InterceptionPlanner::~InterceptionPlanner() = default;

InterceptionResult InterceptionPlanner::Plan(const JointVector& q0, const JointVector& qd0,
                                             double t0_s, const BlockMotion& block,
                                             const std::vector<const BlockMotion*>& others,
                                             unsigned face_mask, const ArmOccupancy* other_arm) {
  const auto start = std::chrono::steady_clock::now();
  InterceptionResult r = impl_->Solve(q0, qd0, t0_s, block, others, other_arm, false, face_mask);
  r.solve_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

InterceptionResult InterceptionPlanner::Replan(const JointVector& q0, const JointVector& qd0,
                                               double t0_s, const BlockMotion& block,
                                               const std::vector<const BlockMotion*>& others,
                                               const ArmOccupancy* other_arm) {
  const auto start = std::chrono::steady_clock::now();
  InterceptionResult r = impl_->Solve(q0, qd0, t0_s, block, others, other_arm, true);
  r.solve_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

void InterceptionPlanner::Reset() { impl_->has_last = false; }

}  // namespace lynxstack::ocp
