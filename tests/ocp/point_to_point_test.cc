#include "lynxstack/ocp/point_to_point.h"

#include <gtest/gtest.h>

#include <cmath>

#include "ipopt_runner.h"
#include "lynxstack/core/course_world.h"
#include "lynxstack/core/cube_grasps.h"
#include "lynxstack/core/forward_kinematics.h"
#include "lynxstack/core/geometry.h"
#include "lynxstack/core/inverse_kinematics.h"
#include "lynxstack/core/random_stream.h"
#include "planning_examples.h"
#include "point_to_point_nlp.h"
#include "slsqp_interception.h"
#include "trajectory_checks.h"

namespace lynxstack::ocp {
namespace {

using examples::At;
using examples::Down;
using examples::Move;
using examples::OnPlate;

// The NLP's gradient and Jacobian against central differences at 50
// seeded points (as interception_test.cc), its structure exact.
TEST(PointToPointNlp, ExactDerivativesMatchFiniteDifferences) {
  const LynxModel model = LynxModel::Al5d();
  const PointToPointOptions options;
  const internal::PointToPointEnds ends = examples::DerivativeCheckEnds();
  internal::SampleGrid grid = internal::SampleGrid::Uniform(3, 4);
  grid = grid.Merged({{{0.1}, {0.33, 0.9}, {0.6}}});
  const internal::PointToPointNlp nlp(model, options, ends, grid);
  test::ExpectExactDerivatives(nlp, 23, 50, 0.3, 2.0);
  test::ExpectMaskedRowsMatch(nlp, 23, 10, 0.3, 2.0);
}

// Checks a move independently at a 1 ms step: joint limits; vertical lift
// and descent (within the corridor + 2 mm, not more than 3 mm below their
// ends); the transfer at or above the clearance (- 2 mm), gripper and
// wrist; the target reached gripper-down at its yaw, at rest.
void ExpectMoveHonoursItsConstraints(const PointToPointPlan& plan, const JointVector& q0,
                                     const Eigen::Isometry3d& X_target,
                                     const PointToPointOptions& options) {
  const LynxModel model = LynxModel::Al5d();
  const double dt = 1e-3;
  JointVector q, qd;
  const test::JointLimitExcess worst = test::WorstJointLimitExcess(
      [&plan](double t, JointVector* q_t, JointVector* qd_t) { plan.Sample(t, q_t, qd_t); },
      plan.t0_s, plan.t_end_s(), options.trajectory.acceleration_limits);
  const Eigen::Vector3d p_start = EndEffectorPose(model, q0).translation();
  double widest = 0, deepest = 1e9, lowest = 1e9;
  for (double t = plan.t0_s + dt; t <= plan.t_end_s() + 1e-12; t += dt) {
    plan.Sample(t, &q, &qd);
    const LynxFramePoses f = ForwardKinematicsAllFrames(model, q);
    const Eigen::Vector3d p = f.X_BF[kNumArmJoints].translation();
    if (t <= plan.t_lift_s() || t >= plan.t_hover_s()) {
      const Eigen::Vector3d e = p - (t <= plan.t_lift_s() ? p_start : X_target.translation());
      widest = std::max(widest, e.head<2>().norm());
      deepest = std::min(deepest, e.z());
    } else {
      lowest = std::min({lowest, p.z(), f.X_BF[4].translation().z()});
    }
  }
  EXPECT_LE(worst.position, 0.0);
  EXPECT_LE(worst.velocity, 0.0);
  EXPECT_LE(worst.acceleration, 0.1);  // finite-difference acceleration over 1 ms
  EXPECT_LE(widest, options.corridor_radius_m + 0.002);
  EXPECT_GE(deepest, -0.003);
  EXPECT_GE(lowest, options.clearance_z_m - 0.002);
  plan.Sample(plan.t_end_s(), &q, &qd);
  const Eigen::Isometry3d X = EndEffectorPose(model, q);
  EXPECT_LT((X.translation() - X_target.translation()).norm(), 1e-6);
  EXPECT_LT((X.linear() - X_target.linear()).norm(), 1e-6);
  EXPECT_LT(qd.norm(), 1e-9);
}

// The course's moves (planning_examples.h) with each Hessian Ipopt can be
// given (Ipopt alone), with the planner's default (the closed form first) and
// with the SLSQP peer, on the same NLP from the same start with the same
// check pass: every solver's plan holds everything a move must.
using examples::SolverCase;

std::vector<SolverCase> EveryPointToPointSolver() {
  std::vector<SolverCase> cases = examples::EverySolver();
  cases.push_back({"ClosedFormFirst", false, HessianMode::kForwardDifferenceOfGradient, true});
  return cases;
}

class PointToPointSolvers : public ::testing::TestWithParam<SolverCase> {};

// Ipopt through the planner, or SLSQP on the planner's NLP.
PointToPointResult Solve(const SolverCase& solver, const LynxModel& model,
                         const PointToPointOptions& options, const JointVector& q0, double t0_s,
                         const Eigen::Isometry3d& X_to) {
  if (!solver.slsqp)
    return PointToPointPlanner(model, options).Plan(q0, JointVector::Zero(), t0_s, X_to);
  PointToPointResult r;
  internal::PointToPointEnds ends;
  Eigen::VectorXd x;
  if (internal::MakePointToPointEnds(model, options, q0, JointVector::Zero(), t0_s, X_to, &ends,
                                     &r.message) != PlanStatus::kSolved ||
      !internal::PointToPointStartGuess(model, options, ends, &x)) {
    r.status = PlanStatus::kNoStart;
    return r;
  }
  const auto make = [&](const internal::SampleGrid& g) -> std::unique_ptr<internal::TrajectoryNlp> {
    return std::make_unique<internal::PointToPointNlp>(model, options, ends, g);
  };
  const internal::SlsqpRefinedOutcome s = internal::SolveWithSlsqpRefined(
      make, internal::SampleGrid::Uniform(3, options.trajectory.samples_per_segment), x,
      options.trajectory.tolerance, options.trajectory.max_refinements);
  r.status = s.success ? PlanStatus::kSolved : PlanStatus::kSolverError;
  r.refinements = s.failed_checks;
  r.constraint_violation = s.violation;
  if (s.success) r.plan = internal::PointToPointNlp(model, options, ends, s.grid).ToPlan(s.x);
  return r;
}

TEST_P(PointToPointSolvers, PicksCarriesAndStacksWithoutSweepingThroughTheTower) {
  const SolverCase solver = GetParam();
  const LynxModel model = LynxModel::Al5d();
  for (const Move& m : examples::CourseMoves()) {
    SCOPED_TRACE(m.what);
    PointToPointOptions options;
    options.clearance_z_m = m.clearance_z_m;
    options.approach_height_m = m.approach_height_m;
    options.trajectory.hessian = solver.hessian;
    options.closed_form_first = solver.closed_form_first;
    ASSERT_TRUE(SolveIk(model, m.from).exact());
    const JointVector q0 = At(m.from);
    const PointToPointResult r = Solve(solver, model, options, q0, 1.5, m.to);
    ASSERT_TRUE(r.ok()) << ToString(r.status) << " " << r.message;
    EXPECT_LT(r.constraint_violation, 1e-5);
    EXPECT_DOUBLE_EQ(r.plan.t0_s, 1.5);
    ExpectMoveHonoursItsConstraints(r.plan, q0, m.to, options);
    // The arm's volume (links as capsules, palm and open fingers as a box)
    // stays out of the tower below the target, for the whole move (at the
    // end the finger tips are 5 mm above its top), and above the
    // turntable's top.
    if (m.tower_layers > 0) {
      const Eigen::Vector3d goal_top = OnPlate(PlatformKind::kGoal) - Eigen::Vector3d(0, 0, 0.01);
      const double top_z = goal_top.z() + course::kBlockEdgeM * m.tower_layers;
      double clearance = 1e9;
      JointVector q, qd;
      for (double t = r.plan.t0_s; t <= r.plan.t_end_s(); t += 1e-3) {
        r.plan.Sample(t, &q, &qd);
        // The tower's blocks, any yaw: their circumscribed radius.
        clearance = std::min(
            clearance, test::ClearanceToColumn(model, q, goal_top.head<2>(),
                                               0.5 * std::sqrt(2.0) * course::kBlockEdgeM, top_z));
        EXPECT_GE(test::ClearanceAboveTurntable(model, q), 0.0);
      }
      EXPECT_GE(clearance, 0.0);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(EveryHessianAndSlsqp, PointToPointSolvers,
                         ::testing::ValuesIn(EveryPointToPointSolver()), examples::SolverName);

// The ends of a move from q0 at rest at t = 0 to `to`; false, with a
// failure, if it has none.
bool EndsOf(const LynxModel& model, const PointToPointOptions& options, const JointVector& q0,
            const Eigen::Isometry3d& to, internal::PointToPointEnds* ends) {
  std::string message;
  const PlanStatus status = internal::MakePointToPointEnds(model, options, q0, JointVector::Zero(),
                                                           0.0, to, ends, &message);
  EXPECT_EQ(status, PlanStatus::kSolved) << message;
  return status == PlanStatus::kSolved;
}

// The objective of the NLP at x with the transfer's duration T, on the
// planner's first grid.
double ObjectiveAt(const internal::PointToPointNlp& nlp, Eigen::VectorXd x, double T) {
  x[internal::kT] = T;
  return nlp.Objective(x, nullptr);
}

// On every course move no constraint but the joint limits binds at rest at
// the lift and hover points, so the default's plan is the closed form
// (Ipopt not run): at rest at both points, its duration the objective's
// least along T unless a shorter one breaks a constraint; a point of the
// NLP, so Ipopt's optimum is no worse, and no more than 1.5 times better
// (docs/BENCHMARKS.md: 1.21 at the median of bench ocp's moves).
TEST(PointToPointPlanner, TheClosedFormIsTheBestPlanAtRestAtBothPoints) {
  const LynxModel model = LynxModel::Al5d();
  for (const examples::Move& m : examples::CourseMoves()) {
    SCOPED_TRACE(m.what);
    PointToPointOptions options;
    options.clearance_z_m = m.clearance_z_m;
    options.approach_height_m = m.approach_height_m;
    const JointVector q0 = At(m.from);
    const PointToPointResult r =
        PointToPointPlanner(model, options).Plan(q0, JointVector::Zero(), 0.0, m.to);
    ASSERT_TRUE(r.ok()) << r.BriefReport();
    ASSERT_TRUE(r.closed_form);
    EXPECT_EQ(r.iterations, 0);
    EXPECT_EQ(r.ipopt_status, -1);
    EXPECT_EQ(r.plan.lift.v1, JointVector::Zero());
    EXPECT_EQ(r.plan.transfer.v0, JointVector::Zero());
    EXPECT_EQ(r.plan.transfer.v1, JointVector::Zero());

    internal::PointToPointEnds ends;
    ASSERT_TRUE(EndsOf(model, options, q0, m.to, &ends));
    const internal::PointToPointNlp nlp(
        model, options, ends,
        internal::SampleGrid::Uniform(3, options.trajectory.samples_per_segment));
    Eigen::VectorXd x(internal::kNumVariables);
    x << r.plan.transfer.q0, r.plan.transfer.v0, r.plan.transfer.q1, r.plan.transfer.v1,
        r.plan.transfer.duration_s;
    const double T = x[internal::kT];
    EXPECT_NEAR(nlp.Objective(x, nullptr), r.objective, 1e-12);
    EXPECT_TRUE(internal::HoldsEverywhere(nlp, x, options.trajectory.tolerance));
    EXPECT_GT(ObjectiveAt(nlp, x, 1.01 * T), r.objective);
    Eigen::VectorXd shorter = x;
    shorter[internal::kT] = 0.99 * T;
    if (internal::HoldsEverywhere(nlp, shorter, options.trajectory.tolerance)) {
      EXPECT_GT(ObjectiveAt(nlp, x, 0.99 * T), r.objective);
    }

    options.closed_form_first = false;
    const PointToPointResult ipopt =
        PointToPointPlanner(model, options).Plan(q0, JointVector::Zero(), 0.0, m.to);
    ASSERT_TRUE(ipopt.ok()) << ipopt.BriefReport();
    EXPECT_GT(ipopt.iterations, 0);
    EXPECT_LE(ipopt.objective, r.objective + 1e-6);
    EXPECT_LT(r.objective, 1.5 * ipopt.objective);
  }
}

// From a pick low and far on static A, the lift point's configuration has
// the wrist (joint 4) within the limits' margin: the closed form's transfer,
// leaving it at rest, is still in it at its first samples (7 mrad beyond),
// so the default runs Ipopt from the start Ipopt alone uses (whose plan
// leaves the lift point moving) and plans exactly what Ipopt alone does
// (bench ocp's seed 1, problem 96).
TEST(PointToPointPlanner, FallsBackToIpoptWhenTheClosedFormBreaksAConstraint) {
  const LynxModel model = LynxModel::Al5d();
  const Eigen::Isometry3d from = Down(Eigen::Vector3d(0.3158, -0.0548, 0.0100), -1.3010);
  const Eigen::Isometry3d to = Down(Eigen::Vector3d(0.2262, 0.1192, 0.1132), 0.2875);
  ASSERT_TRUE(SolveIk(model, from).exact());
  const JointVector q0 = At(from);
  PointToPointOptions options;
  // The premise: the lift point is in the margin.
  internal::PointToPointEnds ends;
  ASSERT_TRUE(EndsOf(model, options, q0, to, &ends));
  JointVector q_l, q_h;
  ASSERT_TRUE(internal::LiftAndHoverConfigurations(model, ends, &q_l, &q_h));
  EXPECT_GT(q_l[3], internal::SampledLimits(model, options.trajectory, 1.0).q_hi[3]);
  const PointToPointResult r =
      PointToPointPlanner(model, options).Plan(q0, JointVector::Zero(), 0.0, to);
  ASSERT_TRUE(r.ok()) << r.BriefReport();
  EXPECT_FALSE(r.closed_form);
  EXPECT_GT(r.iterations, 0);
  ExpectMoveHonoursItsConstraints(r.plan, q0, to, options);
  options.closed_form_first = false;
  const PointToPointResult ipopt =
      PointToPointPlanner(model, options).Plan(q0, JointVector::Zero(), 0.0, to);
  ASSERT_TRUE(ipopt.ok());
  EXPECT_EQ(r.iterations, ipopt.iterations);
  EXPECT_EQ(r.objective, ipopt.objective);
  EXPECT_EQ(r.plan.t_end_s(), ipopt.plan.t_end_s());
}

// HoldsEverywhere on the closed form of a course move and on points a step
// off it: outside the variable bounds, an equality off by more than the
// tolerance, a transfer too quick only between the first grid's samples
// (a rest-to-rest quintic's acceleration is zero at s = 1/2, the one sample
// of a 2-interval grid, and peaks at s = 0.21 and 0.79), not finite.
TEST(HoldsEverywhere, TakesWhatAnIpoptSolutionMustHoldAndNothingElse) {
  const LynxModel model = LynxModel::Al5d();
  const examples::Move m = examples::CourseMoves()[3];  // static A to static B
  PointToPointOptions options;
  options.trajectory.samples_per_segment = 2;
  const double tol = options.trajectory.tolerance;
  internal::PointToPointEnds ends;
  ASSERT_TRUE(EndsOf(model, options, At(m.from), m.to, &ends));
  JointVector q_l, q_h;
  ASSERT_TRUE(internal::LiftAndHoverConfigurations(model, ends, &q_l, &q_h));
  const Eigen::VectorXd x = internal::PointToPointClosedForm(model, options, q_l, q_h);
  const internal::PointToPointNlp nlp(model, options, ends, internal::SampleGrid::Uniform(3, 2));
  double violation = 1.0;
  ASSERT_TRUE(internal::HoldsEverywhere(nlp, x, tol, &violation));
  EXPECT_LE(violation, tol);

  Eigen::VectorXd lower, upper;
  nlp.VariableBounds(&lower, &upper);
  Eigen::VectorXd outside = x;
  outside[internal::kT] = upper[internal::kT] + 1e-9;
  EXPECT_FALSE(internal::HoldsEverywhere(nlp, outside, 1e9));

  Eigen::VectorXd off = x;
  off[0] += 1e-4;  // the lift point's equalities off by ~1e-5
  EXPECT_FALSE(internal::HoldsEverywhere(nlp, off, tol, &violation));
  EXPECT_GT(violation, tol);
  EXPECT_LT(violation, 1e-3);

  // 10 % quicker than the acceleration limit allows breaks it at the
  // peaks; the premise: the velocity, peaking at s = 1/2, stays within its
  // limit.
  const JointVector d = (q_h - q_l).cwiseAbs();
  const internal::SampledLimits limits(model, options.trajectory, 1.0);
  Eigen::VectorXd quick = x;
  quick[internal::kT] = 0.9 * (5.7735 * d.cwiseQuotient(limits.a)).cwiseSqrt().maxCoeff();
  ASSERT_LT((1.875 * d.cwiseQuotient(limits.v) / quick[internal::kT]).maxCoeff(), 1.0);
  ASSERT_FALSE(nlp.Violations(quick).empty());
  EXPECT_FALSE(internal::HoldsEverywhere(nlp, quick, tol, &violation));
  EXPECT_LE(violation, tol);  // every row on the grid holds

  Eigen::VectorXd nan = x;
  nan[7] = std::nan("");
  EXPECT_FALSE(internal::HoldsEverywhere(nlp, nan, 1e9));
}

// A budget that the first solve spends exactly, on a coarse grid whose
// solution the check pass refines: the run stops before the re-solve, with
// the first solve's solution beside the first solve's grid, no refinement
// counted.
TEST(IpoptRunner, ABudgetSpentBetweenPassesReturnsTheLastSolveWithItsGrid) {
  const LynxModel model = LynxModel::Al5d();
  const examples::Move m = examples::CourseMoves()[1];  // static A to the goal
  PointToPointOptions options;
  options.trajectory.samples_per_segment = 2;
  const JointVector q0 = At(m.from);
  internal::PointToPointEnds ends;
  ASSERT_TRUE(EndsOf(model, options, q0, m.to, &ends));
  internal::PrimalDual start;
  ASSERT_TRUE(internal::PointToPointStartGuess(model, options, ends, &start.x));
  const auto make = [&](const internal::SampleGrid& g) -> std::unique_ptr<internal::TrajectoryNlp> {
    return std::make_unique<internal::PointToPointNlp>(model, options, ends, g);
  };
  const internal::SampleGrid grid = internal::SampleGrid::Uniform(3, 2);
  // The first solve alone (no refinement allowed): its iterations, and a
  // solution the check pass fails.
  TrajectorySettings first_only = options.trajectory;
  first_only.max_refinements = 0;
  const internal::RunOutcome first =
      internal::IpoptRunner(first_only).SolveRefined(make, grid, start);
  ASSERT_EQ(first.status, internal::RunStatus::kIterationLimit) << first.message;
  ASSERT_FALSE(make(grid)->Violations(first.solution.x).empty());
  // Unbounded, the run refines once and succeeds.
  const internal::RunOutcome full =
      internal::IpoptRunner(options.trajectory).SolveRefined(make, grid, start);
  ASSERT_TRUE(full.ok()) << full.message;
  EXPECT_GE(full.refinements, 1);
  EXPECT_GT(full.grid.points(), grid.points());
  // With the first solve's iterations as the budget.
  const internal::RunOutcome r =
      internal::IpoptRunner(options.trajectory).SolveRefined(make, grid, start, first.iterations);
  EXPECT_EQ(r.status, internal::RunStatus::kIterationLimit);
  EXPECT_NE(r.message.find("spent the " + std::to_string(first.iterations)), std::string::npos)
      << r.message;
  EXPECT_EQ(r.iterations, first.iterations);
  EXPECT_EQ(r.refinements, 0);
  EXPECT_EQ(r.grid.points(), grid.points());
  EXPECT_EQ(r.solution.x, first.solution.x);
}

TEST(PointToPointPlanner, StatusesInsteadOfThrowing) {
  const LynxModel model = LynxModel::Al5d();
  PointToPointPlanner planner(model);
  const JointVector q0 = At(Down(OnPlate(PlatformKind::kStaticA), 0.0));
  // Out of reach.
  EXPECT_EQ(
      planner.Plan(q0, JointVector::Zero(), 0.0, Down(Eigen::Vector3d(0.8, 0.0, 0.05), 0.0)).status,
      PlanStatus::kNoStart);
  // A start that is not gripper-down (the zero configuration points up).
  EXPECT_EQ(planner
                .Plan(JointVector::Zero(), JointVector::Zero(), 0.0,
                      Down(OnPlate(PlatformKind::kStaticB), 0.0))
                .status,
            PlanStatus::kInvalidInput);
  // A target that is not gripper-down.
  EXPECT_EQ(planner
                .Plan(q0, JointVector::Zero(), 0.0,
                      Eigen::Isometry3d(Eigen::Translation3d(0.2, 0.0, 0.1)))
                .status,
            PlanStatus::kInvalidInput);
  JointVector bad = q0;
  bad[2] = std::nan("");
  EXPECT_EQ(planner.Plan(bad, JointVector::Zero(), 0.0, Down(OnPlate(PlatformKind::kStaticB), 0.0))
                .status,
            PlanStatus::kInvalidInput);
  PointToPointOptions options;
  options.vertical_speed_m_per_s = 0.0;
  PointToPointPlanner bad_options(model, options);
  EXPECT_EQ(
      bad_options.Plan(q0, JointVector::Zero(), 0.0, Down(OnPlate(PlatformKind::kStaticB), 0.0))
          .status,
      PlanStatus::kInvalidInput);
}

}  // namespace
}  // namespace lynxstack::ocp
