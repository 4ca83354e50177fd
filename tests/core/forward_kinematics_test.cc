#include "lynxstack/core/forward_kinematics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "test_utils/compare_matrices.h"
#include "test_utils/random_configurations.h"

namespace lynxstack {
namespace {

using test::CompareMatrices;

struct FkReference {
  JointVector q;
  Eigen::Vector3d p_mm;
};

JointVector Q(double q1, double q2, double q3, double q4, double q5) {
  JointVector q;
  q << q1, q2, q3, q4, q5;
  return q;
}

// docs/COURSE.md, "The robot" (mm, given to 3 decimals).
TEST(ForwardKinematics, MatchesSpecReferencePositions) {
  const LynxModel model = LynxModel::Al5d();
  const FkReference cases[] = {
      {Q(0, 0, 0, 0, 0), {255.325, 0, 222.25}},
      {Q(M_PI / 4, 0, 0, 0, 0), {180.542, 180.542, 222.25}},
      {Q(0, M_PI / 4, 0, 0, 0), {283.815, 0, -1.069}},
      {Q(0, 0, M_PI / 4, 0, 0), {180.542, 0, 41.708}},
      {Q(0, 0, 0, M_PI / 2, 0), {187.325, 0, 154.25}},
      {Q(0.5, 0.3, -0.4, 0.8, 0.2), {247.091, 134.987, 190.621}},
      {Q(-1, 0.6, 0.3, -0.9, 1.0), {144.212, -224.596, 50.004}},
  };
  for (const FkReference& c : cases) {
    const Eigen::Vector3d p = EndEffectorPose(model, c.q).translation();
    // The reference is rounded to 1 um: half a unit of its last digit.
    EXPECT_TRUE(CompareMatrices(p * 1e3, c.p_mm, 0.5e-3 + 1e-9)) << c.q.transpose();
  }
}

// An independent closed form of the AL5D's geometry (no DH matrices): in the
// vertical plane at azimuth q1, with s = q2 + q3 + q4, the upper arm points at
// (sin q2, cos q2), the forearm at (cos(q2 + q3), -sin(q2 + q3)) and the
// approach axis at (cos s, -sin s) in (radial, up) coordinates. The finger
// axis is cos(q5) x4 + sin(q5) y4 with x4 = (sin s, cos s) in the plane and
// y4 = -n the plane's negative normal.
Eigen::Isometry3d ClosedFormPose(const LynxModel& m, const JointVector& q) {
  const double s23 = q[1] + q[2], s = q[1] + q[2] + q[3];
  const double r = m.upper_arm_length_m() * std::sin(q[1]) + m.forearm_length_m() * std::cos(s23) +
                   m.wrist_to_tool_m() * std::cos(s);
  const double z = m.base_height_m() + m.upper_arm_length_m() * std::cos(q[1]) -
                   m.forearm_length_m() * std::sin(s23) - m.wrist_to_tool_m() * std::sin(s);
  const Eigen::Vector3d e_r(std::cos(q[0]), std::sin(q[0]), 0), e_z = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d n = e_z.cross(e_r);
  const Eigen::Vector3d z_E = std::cos(s) * e_r - std::sin(s) * e_z;
  const Eigen::Vector3d x4 = std::sin(s) * e_r + std::cos(s) * e_z;
  const Eigen::Vector3d x_E = std::cos(q[4]) * x4 - std::sin(q[4]) * n;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear().col(0) = x_E;
  X.linear().col(1) = z_E.cross(x_E);
  X.linear().col(2) = z_E;
  X.translation() = r * e_r + z * e_z;
  return X;
}

// The DH product agrees with the closed form to 1e-9 m (in fact to rounding)
// at the course's reference configurations and at 10,000 seeded random ones; the
// closed form at the course's configurations is checked against the course's printed
// values above.
TEST(ForwardKinematics, MatchesIndependentClosedFormTo1e9) {
  const LynxModel model = LynxModel::Al5d();
  std::vector<JointVector> qs = {Q(0, 0, 0, 0, 0),          Q(M_PI / 4, 0, 0, 0, 0),
                                 Q(0, M_PI / 4, 0, 0, 0),   Q(0, 0, M_PI / 4, 0, 0),
                                 Q(0, 0, 0, M_PI / 2, 0),   Q(0.5, 0.3, -0.4, 0.8, 0.2),
                                 Q(-1, 0.6, 0.3, -0.9, 1.0)};
  RandomStream rng(1);
  for (int i = 0; i < 10000; ++i) qs.push_back(test::RandomConfiguration(model, rng));
  for (const JointVector& q : qs) {
    const Eigen::Isometry3d X = EndEffectorPose(model, q);
    const Eigen::Isometry3d Y = ClosedFormPose(model, q);
    ASSERT_TRUE(CompareMatrices(X.translation(), Y.translation(), 1e-9)) << q.transpose();
    ASSERT_TRUE(CompareMatrices(X.linear(), Y.linear(), 1e-12)) << q.transpose();
  }
}

// The zero configuration is exact in closed form, so it is checked to 1e-9 m.
TEST(ForwardKinematics, ZeroConfigurationFramesExact) {
  const LynxModel model = LynxModel::Al5d();
  const LynxFramePoses frames = ForwardKinematicsAllFrames(model, JointVector::Zero());
  const Eigen::Vector3d expected_mm[] = {
      {0, 0, 0},           {0, 0, 76.2}, {0, 0, 222.25}, {187.325, 0, 222.25}, {187.325, 0, 222.25},
      {255.325, 0, 222.25}};
  for (int i = 0; i <= kNumArmJoints; ++i) {
    EXPECT_TRUE(CompareMatrices(frames.X_BF[i].translation(), expected_mm[i] * 1e-3, 1e-9))
        << "frame " << i;
  }
  Eigen::Matrix3d R_expected;
  R_expected.col(0) << 0, 0, 1;
  R_expected.col(1) << 0, -1, 0;
  R_expected.col(2) << 1, 0, 0;
  EXPECT_TRUE(CompareMatrices(frames.X_BF[5].linear(), R_expected, 1e-12));
}

TEST(ForwardKinematics, WristTiltPointsGripperDown) {
  const LynxModel model = LynxModel::Al5d();
  const Eigen::Isometry3d X = EndEffectorPose(model, Q(0, 0, 0, M_PI / 2, 0));
  EXPECT_TRUE(CompareMatrices(X.translation(), Eigen::Vector3d(0.187325, 0, 0.15425), 1e-9));
  EXPECT_TRUE(CompareMatrices(X.linear().col(2), Eigen::Vector3d(0, 0, -1), 1e-12));
}

// Each column of J against a central difference of FK. The linear part is
// d p / d q_i; the angular part is the axis of (R(q + h e_i) R(q - h e_i)^T)
// / 2h. Truncation error is O(h^2 |p'''|) ~ 1e-12 with h = 1e-5 and lengths
// of 0.3 m; rounding is O(eps / h) ~ 1e-11. Tolerance 1e-8.
TEST(GeometricJacobian, MatchesFiniteDifferences) {
  const LynxModel model = LynxModel::Al5d();
  RandomStream rng(20201214);
  const double h = 1e-5;
  for (int trial = 0; trial < 2000; ++trial) {
    const JointVector q = test::RandomConfiguration(model, rng);
    const LynxJacobian J = GeometricJacobian(model, q);
    LynxJacobian J_fd;
    for (int i = 0; i < kNumArmJoints; ++i) {
      JointVector qp = q, qm = q;
      qp[i] += h;
      qm[i] -= h;
      const Eigen::Isometry3d Xp = EndEffectorPose(model, qp);
      const Eigen::Isometry3d Xm = EndEffectorPose(model, qm);
      J_fd.block<3, 1>(0, i) = (Xp.translation() - Xm.translation()) / (2 * h);
      const Eigen::AngleAxisd dR(Xp.linear() * Xm.linear().transpose());
      J_fd.block<3, 1>(3, i) = dR.axis() * dR.angle() / (2 * h);
    }
    ASSERT_TRUE(CompareMatrices(J, J_fd, 1e-8)) << "q = " << q.transpose();
  }
}

// d(J qdot)/dq against central differences of J(q) qdot (h = 1e-6: the
// truncation error is O(h^2) ~ 1e-12, rounding O(eps / h) ~ 1e-10).
TEST(GeometricJacobian, TwistDerivativeMatchesFiniteDifferences) {
  const LynxModel model = LynxModel::Al5d();
  RandomStream rng(99);
  const double h = 1e-6;
  for (int trial = 0; trial < 2000; ++trial) {
    const JointVector q = test::RandomConfiguration(model, rng);
    JointVector qd;
    for (int i = 0; i < kNumArmJoints; ++i) qd[i] = rng.Uniform(-3.0, 3.0);
    const LynxJacobian D = TwistJacobianWrtQ(model, q, qd);
    LynxJacobian D_fd;
    for (int i = 0; i < kNumArmJoints; ++i) {
      JointVector qp = q, qm = q;
      qp[i] += h;
      qm[i] -= h;
      D_fd.col(i) =
          (GeometricJacobian(model, qp) * qd - GeometricJacobian(model, qm) * qd) / (2 * h);
    }
    ASSERT_TRUE(CompareMatrices(D, D_fd, 1e-8)) << "q = " << q.transpose();
  }
}

}  // namespace
}  // namespace lynxstack
