#include "trajectory_checks.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "lynxstack/core/forward_kinematics.h"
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

void ExpectMaskedRowsMatch(const ocp::internal::TrajectoryNlp& nlp, std::uint64_t seed, int points,
                           double t_lo, double t_hi) {
  RandomStream rng(seed);
  const int m = nlp.num_constraints();
  std::vector<bool> needed(static_cast<std::size_t>(m), false);
  for (int r = 0; r < m / 2; ++r) needed[std::size_t(r)] = true;
  int zeroed = 0;
  for (int trial = 0; trial < points; ++trial) {
    Eigen::VectorXd x(ocp::internal::kNumVariables);
    for (int i = 0; i < 20; ++i) x[i] = rng.Uniform(-0.8, 0.8);
    x[ocp::internal::kT] = rng.Uniform(t_lo, t_hi);
    Eigen::VectorXd g, g_masked;
    Eigen::MatrixXd J, J_masked;
    nlp.Constraints(x, &g, &J);
    nlp.Constraints(x, &g_masked, &J_masked, &needed);
    for (int r = 0; r < m; ++r) {
      const bool same = g_masked[r] == g[r] && J_masked.row(r) == J.row(r);
      if (needed[std::size_t(r)]) {
        ASSERT_TRUE(same) << "needed row " << r << ", trial " << trial;
      } else if (!same) {
        ASSERT_EQ(g_masked[r], 0.0) << "row " << r;
        ASSERT_EQ(J_masked.row(r).cwiseAbs().sum(), 0.0) << "row " << r;
        ++zeroed;
      }
    }
  }
  EXPECT_GT(zeroed, 0);  // some block was skipped
}

JointLimitExcess WorstJointLimitExcess(
    const std::function<void(double, JointVector*, JointVector*)>& sample, double t0, double t1,
    const JointVector& acceleration_limits) {
  const LynxModel model = LynxModel::Al5d();
  const double dt = 1e-3;
  JointVector q, qd, qd_prev;
  sample(t0, &q, &qd_prev);
  JointLimitExcess worst;
  for (double t = t0 + dt; t <= t1 + 1e-12; t += dt) {
    sample(t, &q, &qd);
    for (int i = 0; i < kNumArmJoints; ++i) {
      worst.position = std::max(
          {worst.position, q[i] - model.limits[i].upper_rad, model.limits[i].lower_rad - q[i]});
      worst.velocity =
          std::max(worst.velocity, std::abs(qd[i]) - model.limits[i].velocity_rad_per_s);
      worst.acceleration =
          std::max(worst.acceleration, std::abs(qd[i] - qd_prev[i]) / dt - acceleration_limits[i]);
    }
    qd_prev = qd;
  }
  return worst;
}

std::vector<ArmPoint> ArmVolumePoints(const LynxModel& model, const JointVector& q) {
  const LynxFramePoses f = ForwardKinematicsAllFrames(model, q);
  std::vector<ArmPoint> points;
  const auto capsule = [&points](const Eigen::Vector3d& a, const Eigen::Vector3d& b, double r) {
    const int n = std::max(1, int(std::ceil((b - a).norm() / 0.005)));
    for (int k = 0; k <= n; ++k) points.push_back({a + (b - a) * (double(k) / n), r});
  };
  capsule(f.X_BF[1].translation(), f.X_BF[2].translation(), 0.0216);
  capsule(f.X_BF[2].translation(), f.X_BF[4].translation(), 0.0180);
  const Eigen::Isometry3d& X_BE = f.X_BF[kNumArmJoints];
  capsule(f.X_BF[4].translation(), X_BE * Eigen::Vector3d(0.0, 0.0, -0.032), 0.0170);
  for (const double x : {-0.030, 0.030})
    for (const double y : {-0.012, 0.012})
      for (const double z : {-0.042, 0.005})
        points.push_back({X_BE * Eigen::Vector3d(x, y, z), 0.0});
  return points;
}

double ClearanceAboveTurntable(const LynxModel& model, const JointVector& q, double top_z) {
  const Eigen::Vector2d center(0.2, 0.2);
  const double radius = 0.1;
  double lowest = 1e9;
  for (const ArmPoint& a : ArmVolumePoints(model, q)) {
    if ((a.p.head<2>() - center).norm() > radius + a.radius_m) continue;
    lowest = std::min(lowest, a.p.z() - a.radius_m - top_z);
  }
  return lowest;
}

double ClearanceToColumn(const LynxModel& model, const JointVector& q,
                         const Eigen::Vector2d& center_xy, double radius_m, double top_z) {
  double lowest = 1e9;
  for (const ArmPoint& a : ArmVolumePoints(model, q)) {
    const double horizontal = (a.p.head<2>() - center_xy).norm() - radius_m;
    const double vertical = a.p.z() - top_z;
    lowest = std::min(lowest, std::max(horizontal, vertical) - a.radius_m);
  }
  return lowest;
}

}  // namespace lynxstack::test
