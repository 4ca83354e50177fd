#include "lynxstack/ocp/interception.h"

#include <gtest/gtest.h>

#include <cmath>

#include "finger_clearance.h"
#include "interception_nlp.h"
#include "lynxstack/core/course_world.h"
#include "lynxstack/core/cube_grasps.h"
#include "lynxstack/core/forward_kinematics.h"
#include "lynxstack/core/geometry.h"
#include "lynxstack/core/inverse_kinematics.h"
#include "lynxstack/core/random_stream.h"
#include "planning_examples.h"
#include "slsqp_interception.h"
#include "test_utils/compare_matrices.h"
#include "trajectory_checks.h"

namespace lynxstack::ocp {
namespace {

// The motion of a block on the table, field by field (core/turntable_motion.h).
TurntableMotion Motion(const Eigen::Vector2d& center, double omega, double radius, double phase,
                       double yaw, double height, double t_ref) {
  TurntableMotion m;
  m.center_m = center;
  m.omega_rad_per_s = omega;
  m.radius_m = radius;
  m.phase_at_ref_rad = phase;
  m.yaw_at_ref_rad = yaw;
  m.height_m = height;
  m.t_ref_s = t_ref;
  return m;
}

// A block on the turntable seen from red's base: the table's centre is at
// (0.2, 0.2) in red's base frame; its top at 0.05, block centres at 0.06.
TurntableBlockMotion Block(double phase, double omega = 0.5, double radius = 0.06) {
  return TurntableBlockMotion(Motion({0.2, 0.2}, omega, radius, phase, 0.3, 0.06, 0.0));
}

// The objective's gradient and every constraint's Jacobian against central
// differences at 50 seeded points (trajectory_checks.h).
TEST(InterceptionNlp, ExactDerivativesMatchFiniteDifferences) {
  const LynxModel model = LynxModel::Al5d();
  const InterceptionOptions options;
  const TurntableBlockMotion block = Block(-2.4);
  JointVector q0 = JointVector::Zero(), qd0 = JointVector::Zero();
  qd0[0] = 0.2;
  // A grid with the coarse points and uneven ones, both halves of the
  // approach (the keep-out rows start at s = 0.5).
  internal::SampleGrid grid = internal::SampleGrid::Uniform(2, 4);
  grid = grid.Merged({{{0.1, 0.6, 0.93}, {0.3, 0.71}}});
  const internal::InterceptionNlp nlp(model, options, q0, qd0, 0.0, block, 1, grid);
  test::ExpectExactDerivatives(nlp, 17, 50, 0.4, 2.0);
  test::ExpectMaskedRowsMatch(nlp, 17, 10, 0.4, 2.0);
}

// Checks a plan independently, at a 1 ms step: limits, and the grasp.
void ExpectPlanHonoursItsConstraints(const InterceptionPlan& plan, const BlockMotion& block,
                                     const InterceptionOptions& options) {
  const LynxModel model = LynxModel::Al5d();
  const double dt = 1e-3;
  JointVector q, qd;
  const test::JointLimitExcess worst = test::WorstJointLimitExcess(
      [&plan](double t, JointVector* q_t, JointVector* qd_t) { plan.Sample(t, q_t, qd_t); },
      plan.t0_s, plan.t_grasp_s(), options.trajectory.acceleration_limits);
  EXPECT_LE(worst.position, 0.0);
  EXPECT_LE(worst.velocity, 0.0);
  // Keep-out over the turntable during the approach (gripper, wrist centre
  // and elbow: above keep_out_z within its radius, the bound falling to the
  // ground over the falloff beyond), corridor during the descent: the check
  // pass holds them to 1 mm on its 32-point grid; 2 mm between its points.
  const auto keep_out_margin = [&options](const Eigen::Vector3d& p) {
    const double R = options.keep_out_radius_m, F = options.keep_out_falloff_m;
    const double u_f = (R + F) * (R + F) - R * R;
    const double u = std::max(0.0, (p.head<2>() - options.keep_out_center_m).squaredNorm() - R * R);
    return p.z() - (options.keep_out_z_m - options.keep_out_z_m * (u / u_f) * (u / u_f));
  };
  double lowest = 1e9, widest = 0.0, deepest = 1e9;
  for (double t = plan.t0_s; t <= plan.t_approach_s(); t += dt) {
    plan.Sample(t, &q, &qd);
    const LynxFramePoses f = ForwardKinematicsAllFrames(model, q);
    lowest = std::min({lowest, keep_out_margin(f.X_BF[kNumArmJoints].translation()),
                       keep_out_margin(f.X_BF[4].translation()),
                       keep_out_margin(f.X_BF[2].translation())});
  }
  for (double t = plan.t_approach_s(); t <= plan.t_grasp_s(); t += dt) {
    plan.Sample(t, &q, &qd);
    const Eigen::Vector3d e = EndEffectorPose(model, q).translation() - block.Position(t);
    widest = std::max(widest, e.head<2>().norm());
    deepest = std::min(deepest, e.z());
  }
  EXPECT_GE(lowest, -0.002);
  // The point keep-out above, 3.5 cm over the table, is meant to keep the
  // arm's volume (links as capsules, the palm and open fingers as a box)
  // above the table's top for the whole plan, the descent and grasp
  // included (measured at least 4.3 mm: the finger tips at the grasp)...
  double volume_clearance = 1e9, over_blocks = 1e9;
  for (double t = plan.t0_s; t <= plan.t_end_s(); t += dt) {
    plan.Sample(t, &q, &qd);
    volume_clearance = std::min(volume_clearance, test::ClearanceAboveTurntable(model, q));
    if (t <= plan.t_approach_s()) {
      over_blocks = std::min(over_blocks, test::ClearanceAboveTurntable(model, q, 0.07));
    }
  }
  EXPECT_GE(volume_clearance, 0.0);
  // ...and, until the descent starts, above the tops of any blocks on the
  // table (z = 0.07 m; measured at least 15 mm, the finger tips at the
  // approach point): no link passes through another block.
  EXPECT_GE(over_blocks, 0.0);
  EXPECT_LE(widest, options.corridor_radius_m + 0.002);
  EXPECT_GE(deepest, -0.003);
  // Finite-difference acceleration over 1 ms: within 0.1 rad/s^2 of exact.
  EXPECT_LE(worst.acceleration, 0.1);
  // At the grasp: on the block, pointing down, moving with it.
  plan.Sample(plan.t_grasp_s(), &q, &qd);
  const Eigen::Isometry3d X = EndEffectorPose(model, q);
  const double tg = plan.t_grasp_s();
  EXPECT_LT((X.translation() - block.Position(tg)).norm(), 1e-4);
  EXPECT_LT((X.linear().col(2) - Eigen::Vector3d(0, 0, -1)).norm(), 1e-4);
  const Eigen::Vector3d v = (GeometricJacobian(model, q) * qd).head<3>();
  EXPECT_LT((v - block.Velocity(tg)).norm(), 1e-4);
  // The fingers close across two faces: x_E along a face normal.
  const double yaw_E = std::atan2(X.linear()(1, 0), X.linear()(0, 0));
  EXPECT_NEAR(std::remainder(yaw_E - block.Yaw(tg), M_PI / 2), 0.0, 1e-4);
  // Above the block's top before the descent starts... and hovering 3 cm
  // above it at the approach point.
  plan.Sample(plan.t_approach_s(), &q, &qd);
  const Eigen::Vector3d pa = EndEffectorPose(model, q).translation();
  EXPECT_LT((pa - block.Position(plan.t_approach_s()) - Eigen::Vector3d(0, 0, 0.03)).norm(), 1e-4);
  // Still on the block at the end of the co-moving phase.
  plan.Sample(plan.t_end_s(), &q, &qd);
  EXPECT_LT((EndEffectorPose(model, q).translation() - block.Position(plan.t_end_s())).norm(),
            options.co_move_tolerance_m + 1e-6);
}

// The course's interceptions (planning_examples.h) with each Hessian Ipopt
// can be given and with the SLSQP peer, on the same NLP from the same start
// with the same check pass: every solver's plan holds everything an
// interception must.
using examples::SolverCase;

class InterceptionSolvers : public ::testing::TestWithParam<SolverCase> {};

TEST_P(InterceptionSolvers, InterceptsBlocksOnTheTurntable) {
  const SolverCase solver = GetParam();
  const LynxModel model = LynxModel::Al5d();
  InterceptionOptions options;
  options.trajectory.hessian = solver.hessian;
  InterceptionPlanner planner(model, options);
  for (const TurntableMotion& m : examples::InterceptionBlocks()) {
    SCOPED_TRACE("phase " + std::to_string(m.phase_at_ref_rad));
    const TurntableBlockMotion block(m);
    InterceptionPlan plan;
    if (!solver.slsqp) {
      const InterceptionResult r =
          planner.Plan(JointVector::Zero(), JointVector::Zero(), 0.0, block);
      ASSERT_TRUE(r.ok()) << r.BriefReport();
      EXPECT_LT(r.constraint_violation, 1e-5);
      plan = r.plan;
    } else {
      // The NLP keeps references to its inputs: they outlive it here.
      const JointVector q0 = JointVector::Zero(), qd0 = JointVector::Zero();
      Eigen::VectorXd x0;
      int face = 0;
      ASSERT_TRUE(internal::ColdStartGuess(model, options, q0, 0.0, block, {}, &x0, &face));
      const auto make =
          [&](const internal::SampleGrid& g) -> std::unique_ptr<internal::TrajectoryNlp> {
        return std::make_unique<internal::InterceptionNlp>(model, options, q0, qd0, 0.0, block,
                                                           face, g);
      };
      const internal::SlsqpRefinedOutcome s = internal::SolveWithSlsqpRefined(
          make, internal::SampleGrid::Uniform(2, options.trajectory.samples_per_segment), x0,
          options.trajectory.tolerance, options.trajectory.max_refinements);
      ASSERT_TRUE(s.success);
      EXPECT_LT(s.violation, 1e-5);
      plan =
          internal::InterceptionNlp(model, options, q0, qd0, 0.0, block, face, s.grid).ToPlan(s.x);
    }
    ExpectPlanHonoursItsConstraints(plan, block, options);
  }
}

INSTANTIATE_TEST_SUITE_P(EveryHessianAndSlsqp, InterceptionSolvers,
                         ::testing::ValuesIn(examples::EverySolver()), examples::SolverName);

// The summary of a plan: Ipopt's own code, the effort, one line for the log.
TEST(InterceptionPlanner, SummarisesEachPlan) {
  const LynxModel model = LynxModel::Al5d();
  InterceptionPlanner planner(model);
  const InterceptionResult r =
      planner.Plan(JointVector::Zero(), JointVector::Zero(), 0.0,
                   TurntableBlockMotion(examples::InterceptionBlocks()[0]));
  ASSERT_TRUE(r.ok()) << r.BriefReport();
  EXPECT_TRUE(r.ipopt_status_name == "SUCCESS" || r.ipopt_status_name == "STOP_AT_ACCEPTABLE_POINT")
      << r.ipopt_status_name;
  EXPECT_GE(r.ipopt_status, 0);
  EXPECT_GT(r.iterations, 0);
  EXPECT_GT(r.solve_time_s, 0.0);
  EXPECT_EQ(r.BriefReport().rfind(
                std::string(ToString(r.status)) + " (Ipopt " + r.ipopt_status_name + "): ", 0),
            0u)
      << r.BriefReport();
  // Out of reach: no start, so Ipopt never ran, and the report says why.
  const InterceptionResult far =
      planner.Plan(JointVector::Zero(), JointVector::Zero(), 0.0,
                   TurntableBlockMotion(Motion({1.0, 1.0}, 0.5, 0.06, 0.0, 0.0, 0.06, 0.0)));
  EXPECT_EQ(far.status, PlanStatus::kNoStart);
  EXPECT_EQ(far.ipopt_status, -1);
  EXPECT_EQ(far.ipopt_status_name, "");
  EXPECT_NE(far.BriefReport().find(far.message), std::string::npos) << far.BriefReport();
}

TEST(InterceptionPlanner, WarmReplanAfterAPredictionUpdate) {
  const LynxModel model = LynxModel::Al5d();
  InterceptionPlanner planner(model);
  const TurntableBlockMotion block = Block(-2.4);
  const InterceptionResult cold =
      planner.Plan(JointVector::Zero(), JointVector::Zero(), 0.0, block);
  ASSERT_TRUE(cold.ok()) << cold.message;
  // 20 ms later, the arm where the plan put it, the rate re-estimated 1 %
  // higher and the phase 2 mrad off.
  JointVector q, qd;
  cold.plan.Sample(0.02, &q, &qd);
  const TurntableBlockMotion updated(
      Motion(Eigen::Vector2d(0.2, 0.2), 0.505, 0.06, -2.4 + 0.002, 0.3, 0.06, 0.0));
  const InterceptionResult warm = planner.Replan(q, qd, 0.02, updated);
  ASSERT_TRUE(warm.ok()) << warm.message;
  EXPECT_LT(warm.iterations, cold.iterations);
  ExpectPlanHonoursItsConstraints(warm.plan, updated, InterceptionOptions{});
  // The grasp time moves little.
  EXPECT_NEAR(warm.plan.t_grasp_s(), cold.plan.t_grasp_s(), 0.1);
}

// A warm re-plan spends at most replan_max_iterations Ipopt iterations,
// refinements included, and says so when they run out.
// Where a match against the rammer parked red's arm: the wrist (joint 4)
// 11 mrad beyond the check pass's tightened limit, within its hard limit.
// Every interception from there was infeasible, the check pass's first
// samples asking the wrist back inside the margin at once (a match stood
// 40 s so, 0.64 s of Ipopt for these four); the approach's limits take the
// start in now, and each plan holds everything else.
TEST(InterceptionPlanner, PlansFromAStartInTheLimitsMargin) {
  const LynxModel model = LynxModel::Al5d();
  JointVector q0;
  q0 << 0.7752267, 0.1816855, -0.3952147, 1.6927303, 0.9087074;
  const InterceptionOptions options;
  ASSERT_GT(q0[3], internal::SampledLimits(model, options.trajectory, 0.5).q_hi[3]);
  ASSERT_LT(q0[3], model.limits[3].upper_rad);
  InterceptionPlanner planner(model, options);
  for (const TurntableMotion& m : examples::InterceptionBlocks()) {
    const TurntableBlockMotion block(m);
    const InterceptionResult r = planner.Plan(q0, JointVector::Zero(), 0.0, block);
    ASSERT_TRUE(r.ok()) << r.BriefReport();
    ExpectPlanHonoursItsConstraints(r.plan, block, options);
  }
}

// The widened limits take in a start in the margin, and only that.
TEST(SampledLimits, IncludingTakesInTheStartAndNothingElse) {
  const LynxModel model = LynxModel::Al5d();
  const internal::SampledLimits limits(model, TrajectorySettings{}, 1.0);
  JointVector q = 0.5 * (limits.q_lo + limits.q_hi), qd = JointVector::Zero();
  q[3] = limits.q_hi[3] + 0.01;
  q[1] = limits.q_lo[1] - 0.02;
  qd[2] = -(limits.v[2] + 0.1);
  const internal::SampledLimits wider = limits.Including(q, qd);
  for (int i = 0; i < kNumArmJoints; ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ(wider.q_hi[i], i == 3 ? q[3] : limits.q_hi[i]);
    EXPECT_EQ(wider.q_lo[i], i == 1 ? q[1] : limits.q_lo[i]);
    EXPECT_EQ(wider.v[i], i == 2 ? -qd[2] : limits.v[i]);
    EXPECT_EQ(wider.a[i], limits.a[i]);
  }
}

TEST(InterceptionPlanner, AWarmReplanStopsAtItsIterationBudget) {
  const LynxModel model = LynxModel::Al5d();
  const TurntableBlockMotion block = Block(-2.4);
  const TurntableBlockMotion updated(
      Motion(Eigen::Vector2d(0.2, 0.2), 0.52, 0.06, -2.4 + 0.01, 0.3, 0.06, 0.0));
  int unbounded_iterations = 0;
  for (const int budget : {1000, 2, 1}) {
    SCOPED_TRACE("budget " + std::to_string(budget));
    InterceptionOptions options;
    options.replan_max_iterations = budget;
    InterceptionPlanner planner(model, options);
    const InterceptionResult cold =
        planner.Plan(JointVector::Zero(), JointVector::Zero(), 0.0, block);
    ASSERT_TRUE(cold.ok()) << cold.message;
    JointVector q, qd;
    cold.plan.Sample(0.02, &q, &qd);
    const InterceptionResult warm = planner.Replan(q, qd, 0.02, updated);
    EXPECT_LE(warm.iterations, budget);
    if (budget == 1000) {
      ASSERT_TRUE(warm.ok()) << warm.message;
      unbounded_iterations = warm.iterations;
    } else if (budget < unbounded_iterations) {
      EXPECT_EQ(warm.status, PlanStatus::kIterationLimit) << warm.message;
    }
  }
  // The budgets below bind: the re-plan needs more.
  EXPECT_GT(unbounded_iterations, 2);
}

// Each start of a cold plan spends at most cold_start_max_iterations, its
// re-solves included.
TEST(InterceptionPlanner, AColdPlanStopsAtItsIterationBudget) {
  const LynxModel model = LynxModel::Al5d();
  const TurntableBlockMotion block = Block(-2.4);
  int unbounded_iterations = 0;
  for (const int budget : {1000, 3}) {
    SCOPED_TRACE("budget " + std::to_string(budget));
    InterceptionOptions options;
    options.cold_start_max_iterations = budget;
    options.cold_start_retries = 0;
    InterceptionPlanner planner(model, options);
    const InterceptionResult cold =
        planner.Plan(JointVector::Zero(), JointVector::Zero(), 0.0, block);
    EXPECT_LE(cold.iterations, budget);
    if (budget == 1000) {
      ASSERT_TRUE(cold.ok()) << cold.message;
      unbounded_iterations = cold.iterations;
    } else {
      EXPECT_EQ(cold.status, PlanStatus::kIterationLimit) << cold.message;
    }
  }
  EXPECT_GT(unbounded_iterations, 3);
}

// Seeded problems as a match poses them (any phase, 0.3 to 1.0 rad/s, the
// arm at rest at its start or hovering over the table), on a deliberately
// coarse grid (one sample per segment): the check pass must refine some,
// and every plan returned must hold between its samples. With both
// Hessians.
TEST(InterceptionPlanner, CheckPassRefinesUntilTheTrajectoryHoldsBetweenSamples) {
  const LynxModel model = LynxModel::Al5d();
  for (const HessianMode hessian :
       {HessianMode::kCentralDifferenceOfGradient, HessianMode::kLimitedMemory}) {
    InterceptionOptions options;
    options.trajectory.samples_per_segment = 2;
    options.trajectory.hessian = hessian;
    InterceptionPlanner planner(model, options);
    RandomStream rng(5);
    int solved = 0, refined = 0;
    for (int k = 0; k < 15; ++k) {
      const TurntableBlockMotion block(Motion({0.2, 0.2}, rng.Uniform(0.3, 1.0),
                                              rng.Uniform(0.02, 0.08), rng.Uniform(-M_PI, M_PI),
                                              rng.Uniform(0, M_PI / 2), 0.06, 0.0));
      // At rest at q = 0, hovering over the table's near edge, or low over
      // static A beside it (the approach may have to climb over the table).
      JointVector q0 = JointVector::Zero();
      const Eigen::Vector3d starts[] = {{0.2, 0.1, 0.12}, {0.3, -0.05, 0.03}};
      if (k % 3 > 0) {
        const IkResult ik = SolveIk(model, MakePose(TopGraspRotation(0.0), starts[k % 3 - 1]));
        ASSERT_TRUE(ik.exact());
        q0 = ik.solutions.front();
      }
      const InterceptionResult r = planner.Plan(q0, JointVector::Zero(), 0.0, block);
      if (!r.ok()) continue;
      ++solved;
      refined += r.refinements > 0 ? 1 : 0;
      SCOPED_TRACE("problem " + std::to_string(k));
      ExpectPlanHonoursItsConstraints(r.plan, block, options);
    }
    EXPECT_GE(solved, 6);
    EXPECT_GE(refined, 1);
  }
}

// The retry starts: skip = k gives the (k+1)-th approach duration with a
// plausible grasp, later than the k-th; beyond the last, none.
TEST(InterceptionNlp, ColdStartGuessSkipsToLaterApproachDurations) {
  const LynxModel model = LynxModel::Al5d();
  const InterceptionOptions options;
  const TurntableBlockMotion block = Block(-2.4);
  double previous_T = 0.0;
  int found = 0;
  for (int skip = 0; skip < 10; ++skip) {
    Eigen::VectorXd x(internal::kNumVariables);
    int face = -1;
    if (!internal::ColdStartGuess(model, options, JointVector::Zero(), 0.0, block, {}, &x, &face,
                                  skip))
      break;
    ++found;
    EXPECT_GT(x[internal::kT], previous_T) << "skip " << skip;
    EXPECT_GE(face, 0);
    previous_T = x[internal::kT];
  }
  EXPECT_GE(found, 2);
  EXPECT_LT(found, 10);  // seven durations are tried
}

// A neighbour 26 mm outwards on the table blocks the face whose fingers
// close radially; the planner closes them across the other pair, and the
// fingers clear it all the way down. Neighbours on four sides: no face.
TEST(InterceptionPlanner, OpenFingersClearTheNeighbours) {
  const LynxModel model = LynxModel::Al5d();
  InterceptionPlanner planner(model);
  const double phase = -2.4, radius = 0.05;
  const TurntableBlockMotion target(Motion({0.2, 0.2}, 0.5, radius, phase, phase, 0.06, 0.0));
  const TurntableBlockMotion outside(
      Motion({0.2, 0.2}, 0.5, radius + 0.026, phase, phase, 0.06, 0.0));
  const InterceptionResult r =
      planner.Plan(JointVector::Zero(), JointVector::Zero(), 0.0, target, {&outside});
  ASSERT_TRUE(r.ok()) << r.message;
  JointVector q, qd;
  double worst = 1e9;
  for (double t = r.plan.t_approach_s(); t <= r.plan.t_end_s(); t += 0.002) {
    r.plan.Sample(t, &q, &qd);
    const Eigen::Isometry3d X = EndEffectorPose(model, q);
    const double psi = std::atan2(X.linear()(1, 0), X.linear()(0, 0));
    worst =
        std::min(worst, internal::ClearanceToOthers(model.gripper, model.gripper.open_half_width_m,
                                                    X.translation(), psi, {&outside}, t));
  }
  EXPECT_GE(worst, kFingerClearanceMarginM - 1e-4);
  // The fingers close tangentially: x_E across the radial direction.
  r.plan.Sample(r.plan.t_grasp_s(), &q, &qd);
  const Eigen::Isometry3d X = EndEffectorPose(model, q);
  const Eigen::Vector2d radial =
      (target.Position(r.plan.t_grasp_s()).head<2>() - Eigen::Vector2d(0.2, 0.2)).normalized();
  EXPECT_LT(std::abs(X.linear().col(0).head<2>().dot(radial)), 0.05);
  // Neighbours on all four sides, 26 mm off: no face clears them.
  const double dphi = 0.026 / radius;
  const TurntableBlockMotion inside(
      Motion({0.2, 0.2}, 0.5, radius - 0.026, phase, phase, 0.06, 0.0));
  const TurntableBlockMotion ahead(
      Motion({0.2, 0.2}, 0.5, radius, phase + dphi, phase + dphi, 0.06, 0.0));
  const TurntableBlockMotion behind(
      Motion({0.2, 0.2}, 0.5, radius, phase - dphi, phase - dphi, 0.06, 0.0));
  EXPECT_EQ(planner
                .Plan(JointVector::Zero(), JointVector::Zero(), 0.0, target,
                      {&outside, &inside, &ahead, &behind})
                .status,
            InterceptionStatus::kNoStart);
}

TEST(InterceptionPlanner, StatusesInsteadOfThrowing) {
  const LynxModel model = LynxModel::Al5d();
  InterceptionPlanner planner(model);
  // A block far out of reach.
  const TurntableBlockMotion far(Motion(Eigen::Vector2d(1.0, 1.0), 0.5, 0.06, 0.0, 0.0, 0.06, 0.0));
  EXPECT_EQ(planner.Plan(JointVector::Zero(), JointVector::Zero(), 0.0, far).status,
            InterceptionStatus::kNoStart);
  JointVector bad = JointVector::Zero();
  bad[1] = std::nan("");
  EXPECT_EQ(planner.Plan(bad, JointVector::Zero(), 0.0, Block(-2.4)).status,
            InterceptionStatus::kInvalidInput);
  InterceptionOptions options;
  options.trajectory.samples_per_segment = 1;
  InterceptionPlanner bad_options(model, options);
  EXPECT_EQ(bad_options.Plan(JointVector::Zero(), JointVector::Zero(), 0.0, Block(-2.4)).status,
            InterceptionStatus::kInvalidInput);
}

}  // namespace
}  // namespace lynxstack::ocp
