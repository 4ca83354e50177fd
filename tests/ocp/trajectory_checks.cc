#include "trajectory_checks.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "lynxstack/core/random_stream.h"

namespace lynxstack::test {

void ExpectExactDerivatives(const ocp::internal::TrajectoryNlp& nlp, std::uint64_t seed, int points,
                            double t_lo, double t_hi) {
  RandomStream rng(seed);
  for (int trial = 0; trial < points; ++trial) {
    Eigen::VectorXd x(ocp::internal::kNumVariables);
    for (int i = 0; i < 20; ++i) x[i] = rng.Uniform(-0.8, 0.8);
    x[ocp::internal::kT] = rng.Uniform(t_lo, t_hi);
    Eigen::VectorXd grad, g;
    Eigen::MatrixXd J;
    nlp.Objective(x, &grad);
    nlp.Constraints(x, &g, &J);
    Eigen::MatrixXd outside = J;
    for (const auto& [row, col] : nlp.JacobianStructure()) outside(row, col) = 0.0;
    ASSERT_EQ(outside.cwiseAbs().maxCoeff(), 0.0) << "trial " << trial;
    const double h = 1e-6;
    for (int j = 0; j < ocp::internal::kNumVariables; ++j) {
      Eigen::VectorXd xp = x, xm = x, gp, gm;
      xp[j] += h;
      xm[j] -= h;
      const double df = (nlp.Objective(xp, nullptr) - nlp.Objective(xm, nullptr)) / (2 * h);
      EXPECT_NEAR(grad[j], df, 1e-6 * (1.0 + std::abs(df))) << "objective, variable " << j;
      nlp.Constraints(xp, &gp, nullptr);
      nlp.Constraints(xm, &gm, nullptr);
      const Eigen::VectorXd dg = (gp - gm) / (2 * h);
      for (int r = 0; r < nlp.num_constraints(); ++r) {
        ASSERT_NEAR(J(r, j), dg[r], 1e-6 * (1.0 + std::abs(dg[r])))
            << "constraint " << r << ", variable " << j << ", trial " << trial;
      }
    }
  }
}

JointLimitExcess WorstJointLimitExcess(const std::function<void(double, JointVector*, JointVector*)>& sample,
                                       double t0, double t1, const JointVector& acceleration_limits) {
  const LynxModel model = LynxModel::Al5d();
  const double dt = 1e-3;
  JointVector q, qd, qd_prev;
  sample(t0, &q, &qd_prev);
  JointLimitExcess worst;
  for (double t = t0 + dt; t <= t1 + 1e-12; t += dt) {
    sample(t, &q, &qd);
    for (int i = 0; i < kNumArmJoints; ++i) {
      worst.position = std::max({worst.position, q[i] - model.limits[i].upper_rad, model.limits[i].lower_rad - q[i]});
      worst.velocity = std::max(worst.velocity, std::abs(qd[i]) - model.limits[i].velocity_rad_per_s);
      worst.acceleration = std::max(worst.acceleration, std::abs(qd[i] - qd_prev[i]) / dt - acceleration_limits[i]);
    }
    qd_prev = qd;
  }
  return worst;
}

}  // namespace lynxstack::test
