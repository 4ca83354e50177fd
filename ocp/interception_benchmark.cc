#include "lynxstack/ocp/interception_benchmark.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "interception_nlp.h"
#include "lynxstack/core/cube_grasps.h"
#include "lynxstack/core/forward_kinematics.h"
#include "lynxstack/core/geometry.h"
#include "lynxstack/core/inverse_kinematics.h"
#include "lynxstack/core/random_stream.h"
#include "lynxstack/ocp/interception.h"
#include "lynxstack/ocp/point_to_point.h"
#include "point_to_point_nlp.h"
#include "slsqp_interception.h"

namespace lynxstack::ocp {
namespace {

double Ms(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

}  // namespace

Quantiles QuantilesOf(std::vector<double> v) {
  Quantiles q;
  if (v.empty()) return q;
  std::sort(v.begin(), v.end());
  const auto at = [&v](double p) { return v[std::size_t(std::floor(p * double(v.size() - 1)))]; };
  q.median = at(0.5);
  q.p90 = at(0.9);
  q.p99 = at(0.99);
  q.max = v.back();
  return q;
}

// Where a match leaves red's arm: at rest, hovering over its static
// platforms or its goal, or over the turntable, gripper down.
JointVector BenchmarkStartConfiguration(const LynxModel& model, RandomStream& rng) {
  const int kind = int(rng.UniformIndex(4));
  if (kind == 0) return JointVector::Zero();
  // Base-frame hover points (red's layout: static A (300, -50), static B
  // (200, -175), goal (100, -300), turntable (200, 200), mm).
  const Eigen::Vector3d centers[] = {{0.30, -0.05, 0.08}, {0.10, -0.30, 0.12}, {0.20, 0.10, 0.12}};
  for (int attempt = 0; attempt < 20; ++attempt) {
    const Eigen::Vector3d p =
        centers[kind - 1] +
        Eigen::Vector3d(rng.Uniform(-0.04, 0.04), rng.Uniform(-0.04, 0.04), rng.Uniform(0.0, 0.05));
    const IkResult ik = SolveIk(model, MakePose(TopGraspRotation(rng.Uniform(-M_PI, M_PI)), p));
    if (ik.exact()) return ik.solutions.front();
  }
  return JointVector::Zero();
}

// A gripper-down pose over one of red's places (0 static A, 1 static B,
// 2 goal: a block's centre, up to 3 cm off the plate's centre; 3 over the
// turntable at 9 to 12 cm), any yaw, reachable exactly; false after 20
// tries.
bool BenchmarkPlace(const LynxModel& model, int place, RandomStream& rng, Eigen::Isometry3d* X) {
  const Eigen::Vector3d centres[] = {
      {0.30, -0.05, 0.01}, {0.20, -0.175, 0.03}, {0.10, -0.30, 0.05}, {0.20, 0.10, 0.09}};
  for (int attempt = 0; attempt < 20; ++attempt) {
    Eigen::Vector3d p =
        centres[place] + Eigen::Vector3d(rng.Uniform(-0.03, 0.03), rng.Uniform(-0.03, 0.03), 0.0);
    if (place == 3) p.z() += rng.Uniform(0.0, 0.03);
    *X = MakePose(TopGraspRotation(rng.Uniform(-M_PI, M_PI)), p);
    if (SolveIk(model, *X).exact()) return true;
  }
  return false;
}

TurntableMotion BenchmarkBlockMotion(RandomStream& rng) {
  TurntableMotion motion;
  motion.omega_rad_per_s = rng.Uniform(0.3, 1.0);
  motion.radius_m = rng.Uniform(0.01, 0.085);
  motion.phase_at_ref_rad = rng.Uniform(-M_PI, M_PI);
  motion.yaw_at_ref_rad = rng.Uniform(0.0, M_PI / 2);
  motion.center_m = Eigen::Vector2d(0.2, 0.2);
  motion.height_m = 0.06;
  return motion;
}

namespace {

// One point-to-point solver's samples over the benchmark's problems.
class SolverSamples {
 public:
  // A problem the solver attempted: its plan if it succeeded (else null),
  // its time, iterations (or evaluations), whether the check pass refined
  // it and whether it was the closed form.
  void Add(const LynxModel& model, const PointToPointOptions& options, const JointVector& q0,
           const PointToPointPlan* plan, double ms, int iterations, bool refined,
           bool closed_form) {
    ++attempted_;
    if (!plan) return;
    ms_.push_back(ms);
    iterations_.push_back(iterations);
    durations_.push_back(plan->t_end_s() - plan->t0_s);
    refined_ += refined ? 1 : 0;
    closed_form_ += closed_form ? 1 : 0;
    // Its lowest point in the transfer and its widest in the lift and the
    // descent, 1 ms apart.
    const Eigen::Vector3d p_start = EndEffectorPose(model, q0).translation();
    JointVector q, qd;
    plan->Sample(plan->t_end_s(), &q, &qd);
    const Eigen::Vector3d p_target = EndEffectorPose(model, q).translation();
    for (double t = plan->t0_s; t <= plan->t_end_s(); t += 1e-3) {
      plan->Sample(t, &q, &qd);
      const LynxFramePoses f = ForwardKinematicsAllFrames(model, q);
      const Eigen::Vector3d p = f.X_BF[kNumArmJoints].translation();
      if (t <= plan->t_lift_s() || t >= plan->t_hover_s()) {
        const Eigen::Vector3d e = p - (t <= plan->t_lift_s() ? p_start : p_target);
        widest_ = std::max(widest_, e.head<2>().norm());
      } else {
        lowest_ = std::min({lowest_, p.z() - options.clearance_z_m,
                            f.X_BF[4].translation().z() - options.clearance_z_m});
      }
    }
  }

  // Success rates over `feasible` problems.
  PointToPointSolverStats Stats(int feasible) const {
    PointToPointSolverStats s;
    s.attempted = attempted_;
    s.succeeded = int(ms_.size());
    s.success_rate = feasible ? double(s.succeeded) / feasible : 0.0;
    s.cold_ms = QuantilesOf(ms_);
    s.cold_samples_ms = ms_;
    s.iterations = QuantilesOf(iterations_);
    s.refined_fraction = s.succeeded ? double(refined_) / s.succeeded : 0.0;
    s.duration_s = QuantilesOf(durations_);
    s.least_clearance_m = s.succeeded ? lowest_ : 0.0;
    s.widest_corridor_m = widest_;
    s.closed_form = closed_form_;
    return s;
  }

 private:
  int attempted_ = 0, refined_ = 0, closed_form_ = 0;
  std::vector<double> ms_, iterations_, durations_;
  double lowest_ = 1e9, widest_ = 0.0;
};

}  // namespace

PointToPointBenchmarkResult RunPointToPointBenchmark(int problems, std::uint64_t seed,
                                                     const TrajectorySettings& settings) {
  const LynxModel model = LynxModel::Al5d();
  PointToPointOptions options;
  options.trajectory = settings;
  options.closed_form_first = false;
  PointToPointPlanner ipopt_planner(model, options);
  PointToPointOptions default_options = options;
  default_options.closed_form_first = true;
  PointToPointPlanner default_planner(model, default_options);
  RandomStream rng(seed);
  PointToPointBenchmarkResult out;
  SolverSamples ipopt, closed_form, slsqp;
  std::vector<double> ratios, objective_ratios;
  for (int k = 0; k < problems; ++k) {
    ++out.problems;
    const int from = int(rng.UniformIndex(4));
    const int to = (from + 1 + int(rng.UniformIndex(3))) % 4;  // another place
    Eigen::Isometry3d X_from, X_to;
    if (!BenchmarkPlace(model, from, rng, &X_from) || !BenchmarkPlace(model, to, rng, &X_to)) {
      ++out.no_start;
      continue;
    }
    const JointVector q0 = SolveIk(model, X_from).solutions.front();
    // The two planners in alternating order, so that neither always runs on
    // the other's warm caches.
    PointToPointResult r, d;
    double r_ms = 0.0, d_ms = 0.0;
    for (int pass = 0; pass < 2; ++pass) {
      const bool ipopt_now = (pass == 0) == (k % 2 == 0);
      const auto t_start = std::chrono::steady_clock::now();
      PointToPointResult result =
          (ipopt_now ? ipopt_planner : default_planner).Plan(q0, JointVector::Zero(), 0.0, X_to);
      const double ms = Ms(t_start, std::chrono::steady_clock::now());
      (ipopt_now ? r : d) = std::move(result);
      (ipopt_now ? r_ms : d_ms) = ms;
    }
    if (r.status == PlanStatus::kNoStart) {
      ++out.no_start;
      continue;
    }
    ipopt.Add(model, options, q0, r.ok() ? &r.plan : nullptr, r_ms, r.iterations, r.refinements > 0,
              r.closed_form);
    closed_form.Add(model, options, q0, d.ok() ? &d.plan : nullptr, d_ms, d.iterations,
                    d.refinements > 0, d.closed_form);
    if (r.ok() && d.ok()) {
      ratios.push_back(d.plan.t_end_s() / r.plan.t_end_s());
      objective_ratios.push_back(d.objective / r.objective);
    }
    // SLSQP from the same start on the same NLP, same check pass; the time
    // includes the ends and the start guess, as the planners' do.
    const auto t_start = std::chrono::steady_clock::now();
    internal::PointToPointEnds ends;
    std::string message;
    internal::MakePointToPointEnds(model, options, q0, JointVector::Zero(), 0.0, X_to, &ends,
                                   &message);
    Eigen::VectorXd x;
    internal::SlsqpRefinedOutcome s;
    if (message.empty() && internal::PointToPointStartGuess(model, options, ends, &x)) {
      s = internal::SolveWithSlsqpRefined(
          [&](const internal::SampleGrid& g) -> std::unique_ptr<internal::TrajectoryNlp> {
            return std::make_unique<internal::PointToPointNlp>(model, options, ends, g);
          },
          internal::SampleGrid::Uniform(3, settings.samples_per_segment), x, settings.tolerance,
          settings.max_refinements);
    }
    const double s_ms = Ms(t_start, std::chrono::steady_clock::now());
    PointToPointPlan s_plan;
    if (s.success) s_plan = internal::PointToPointNlp(model, options, ends, s.grid).ToPlan(s.x);
    slsqp.Add(model, options, q0, s.success ? &s_plan : nullptr, s_ms, s.evaluations,
              s.failed_checks > 0, false);
    if (r.ok() || d.ok() || s.success) ++out.feasible;
  }
  out.ipopt = ipopt.Stats(out.feasible);
  out.closed_form = closed_form.Stats(out.feasible);
  out.slsqp = slsqp.Stats(out.feasible);
  out.duration_ratio = QuantilesOf(ratios);
  out.objective_ratio = QuantilesOf(objective_ratios);
  return out;
}

InterceptionBenchmarkResult RunInterceptionBenchmark(int problems, std::uint64_t seed,
                                                     const InterceptionOptions& options) {
  const LynxModel model = LynxModel::Al5d();
  InterceptionPlanner planner(model, options);
  RandomStream rng(seed);
  InterceptionBenchmarkResult out;
  std::vector<double> ipopt_cold, ipopt_warm, ipopt_iters, ipopt_warm_iters, slsqp_cold,
      slsqp_evals;
  int refined = 0, slsqp_refined = 0;
  for (int k = 0; k < problems; ++k) {
    ++out.problems;
    const TurntableMotion motion = BenchmarkBlockMotion(rng);
    const double omega = motion.omega_rad_per_s, radius = motion.radius_m,
                 phase = motion.phase_at_ref_rad;
    const TurntableBlockMotion block(motion);
    const JointVector q0 = BenchmarkStartConfiguration(model, rng);
    const JointVector qd0 = JointVector::Zero();
    // The perturbation a re-estimate brings 20 ms later.
    const double d_omega = 0.005 * omega * rng.Gaussian();
    const double d_phase = 0.002 * rng.Gaussian();
    const double d_radius = 0.0005 * rng.Gaussian();

    Eigen::VectorXd x0(internal::kNumVariables);
    int face = 0;
    if (!internal::ColdStartGuess(model, options, q0, 0.0, block, {}, &x0, &face)) {
      ++out.no_start;
      continue;
    }
    planner.Reset();
    auto t_start = std::chrono::steady_clock::now();
    const InterceptionResult cold = planner.Plan(q0, qd0, 0.0, block);
    auto t_end = std::chrono::steady_clock::now();
    ++out.ipopt.attempted;
    if (cold.ok()) {
      ++out.ipopt.succeeded;
      ipopt_cold.push_back(Ms(t_start, t_end));
      ipopt_iters.push_back(cold.iterations);
      refined += cold.refinements > 0 ? 1 : 0;
      JointVector q, qd;
      cold.plan.Sample(0.02, &q, &qd);
      TurntableMotion moved = motion;
      moved.omega_rad_per_s = omega + d_omega;
      moved.radius_m = radius + d_radius;
      moved.phase_at_ref_rad = phase + d_phase;
      const TurntableBlockMotion updated(moved);
      t_start = std::chrono::steady_clock::now();
      const InterceptionResult warm = planner.Replan(q, qd, 0.02, updated);
      t_end = std::chrono::steady_clock::now();
      if (warm.ok()) {
        ++out.warm_succeeded;
        ipopt_warm.push_back(Ms(t_start, t_end));
        ipopt_warm_iters.push_back(warm.iterations);
      }
    }
    // SLSQP with the same check-and-refine pass as the planner.
    t_start = std::chrono::steady_clock::now();
    const internal::SlsqpRefinedOutcome s = internal::SolveWithSlsqpRefined(
        [&](const internal::SampleGrid& g) -> std::unique_ptr<internal::TrajectoryNlp> {
          return std::make_unique<internal::InterceptionNlp>(model, options, q0, qd0, 0.0, block,
                                                             face, g);
        },
        internal::SampleGrid::Uniform(2, options.trajectory.samples_per_segment), x0,
        options.trajectory.tolerance, options.trajectory.max_refinements);
    t_end = std::chrono::steady_clock::now();
    slsqp_refined += s.failed_checks > 0 ? 1 : 0;
    ++out.slsqp.attempted;
    if (s.success) {
      ++out.slsqp.succeeded;
      slsqp_cold.push_back(Ms(t_start, t_end));
      slsqp_evals.push_back(s.evaluations);
    }
    if (cold.ok() || s.success) ++out.feasible;
  }
  out.ipopt.success_rate = out.feasible ? double(out.ipopt.succeeded) / out.feasible : 0.0;
  out.slsqp.success_rate = out.feasible ? double(out.slsqp.succeeded) / out.feasible : 0.0;
  out.ipopt.cold_ms = QuantilesOf(ipopt_cold);
  out.ipopt.warm_ms = QuantilesOf(ipopt_warm);
  out.ipopt.cold_samples_ms = ipopt_cold;
  out.ipopt.warm_samples_ms = ipopt_warm;
  out.ipopt.iterations = QuantilesOf(ipopt_iters);
  out.ipopt.warm_iterations = QuantilesOf(ipopt_warm_iters);
  out.ipopt.refined_fraction = out.ipopt.succeeded ? double(refined) / out.ipopt.succeeded : 0.0;
  out.slsqp.refined_fraction =
      out.slsqp.attempted ? double(slsqp_refined) / out.slsqp.attempted : 0.0;
  out.slsqp.cold_ms = QuantilesOf(slsqp_cold);
  out.slsqp.cold_samples_ms = slsqp_cold;
  out.slsqp.iterations = QuantilesOf(slsqp_evals);
  return out;
}

}  // namespace lynxstack::ocp
