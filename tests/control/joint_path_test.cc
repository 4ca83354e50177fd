#include "lynxstack/control/motion/joint_path.h"

#include <gtest/gtest.h>

#include "lynxstack/core/random_stream.h"
#include "test_utils/compare_matrices.h"
#include "test_utils/random_configurations.h"

namespace lynxstack::control {
namespace {

TEST(JointPath, SegmentsJoinWithContinuousPositionAndVelocity) {
  const LynxModel m = LynxModel::Al5d();
  RandomStream rng(3);
  JointPath p =
      JointPath::StartingAt(1.0, test::RandomConfiguration(m, rng), JointVector::Constant(0.3));
  std::vector<double> joins;
  double t = 1.0;
  for (int k = 0; k < 5; ++k) {
    const double T = rng.Uniform(0.1, 1.0);
    p.Append(test::RandomConfiguration(m, rng), JointVector::Constant(rng.Uniform(-1, 1)), T);
    t += T;
    joins.push_back(t);
  }
  EXPECT_DOUBLE_EQ(p.t_start_s(), 1.0);
  EXPECT_NEAR(p.t_end_s(), t, 1e-12);
  joins.pop_back();  // the end: the path then rests
  for (const double tj : joins) {
    JointVector qa, va, qb, vb;
    p.Sample(tj - 1e-9, &qa, &va);
    p.Sample(tj + 1e-9, &qb, &vb);
    EXPECT_TRUE(test::CompareMatrices(qa, qb, 1e-7)) << "t = " << tj;
    EXPECT_TRUE(test::CompareMatrices(va, vb, 1e-6)) << "t = " << tj;
  }
  // The velocity is the derivative of the position everywhere.
  for (double s = p.t_start_s() + 0.01; s < p.t_end_s() - 0.01; s += 0.013) {
    JointVector q0, v0, q1, v1, q, qd;
    p.Sample(s - 1e-6, &q0, &v0);
    p.Sample(s + 1e-6, &q1, &v1);
    p.Sample(s, &q, &qd);
    EXPECT_TRUE(test::CompareMatrices((q1 - q0) / 2e-6, qd, 1e-4)) << "t = " << s;
  }
}

TEST(JointPath, HoldsItsEndsAtRest) {
  const JointVector a = JointVector::Constant(0.1), b = JointVector::Constant(-0.2);
  JointPath p = JointPath::Hold(2.0, a);
  p.Append(b, JointVector::Zero(), 0.5);
  JointVector q, qd;
  p.Sample(1.0, &q, &qd);
  EXPECT_EQ(q, a);
  EXPECT_EQ(qd, JointVector::Zero());
  p.Sample(9.0, &q, &qd);
  EXPECT_TRUE(test::CompareMatrices(q, b, 1e-15));
  EXPECT_EQ(qd, JointVector::Zero());
}

TEST(RestToRestDuration, KeepsEveryJointWithinItsLimits) {
  const LynxModel m = LynxModel::Al5d();
  const JointVector acc = (JointVector() << 20, 20, 30, 50, 50).finished();
  RandomStream rng(4);
  for (int k = 0; k < 500; ++k) {
    const JointVector q0 = test::RandomConfiguration(m, rng),
                      q1 = test::RandomConfiguration(m, rng);
    const double fraction = rng.Uniform(0.3, 1.0);
    const double T = RestToRestDuration(m, q0, q1, acc, fraction);
    JointPath p = JointPath::Hold(0.0, q0);
    p.Append(q1, JointVector::Zero(), T);
    double worst_v = 0.0, worst_a = 0.0;  // as shares of the limits
    for (int i = 0; i <= 400; ++i) {
      JointVector q, qd, qdd;
      p.Sample(T * i / 400.0, &q, &qd, &qdd);
      worst_v =
          std::max(worst_v, qd.cwiseAbs().cwiseQuotient(m.velocity_limits() * fraction).maxCoeff());
      worst_a = std::max(worst_a, qdd.cwiseAbs().cwiseQuotient(acc).maxCoeff());
    }
    // The binding limit is reached (within the 1/400 sampling), none passed.
    EXPECT_LE(worst_v, 1.0 + 1e-9);
    EXPECT_LE(worst_a, 1.0 + 1e-9);
    EXPECT_GT(std::max(worst_v, worst_a), 0.999);
  }
}

TEST(JointPath, FollowsAnInterceptionPlanThroughItsCoMovingPhase) {
  ocp::InterceptionPlan plan;
  plan.t0_s = 1.0;
  plan.approach = {JointVector::Zero(), JointVector::Zero(), JointVector::Constant(0.2),
                   JointVector::Constant(0.1), 0.7};
  plan.descent = {JointVector::Constant(0.2), JointVector::Constant(0.1),
                  JointVector::Constant(0.25), JointVector::Constant(0.05), 0.25};
  plan.co_move_duration_s = 0.3;
  const JointPath p = JointPath::FromPlan(plan);
  EXPECT_NEAR(p.t_end_s(), plan.t_end_s(), 1e-12);
  for (double t = 1.0; t <= plan.t_end_s(); t += 0.01) {
    JointVector q, qd, qp, qdp;
    p.Sample(t, &q, &qd);
    plan.Sample(t, &qp, &qdp);
    EXPECT_TRUE(test::CompareMatrices(q, qp, 1e-12)) << "t = " << t;
    EXPECT_TRUE(test::CompareMatrices(qd, qdp, 1e-12)) << "t = " << t;
  }
}

}  // namespace
}  // namespace lynxstack::control
