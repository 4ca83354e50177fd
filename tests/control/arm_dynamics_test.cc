// InverseDynamics against the mechanics it must obey: the gravity efforts are
// the gradient of the potential energy, the inertia efforts a symmetric
// positive definite M with 1/2 qd^T M qd the kinetic energy, both computed
// here independently from the forward kinematics by central differences.

#include "lynxstack/control/motion/arm_dynamics.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "lynxstack/core/forward_kinematics.h"
#include "lynxstack/core/random_stream.h"
#include "test_utils/compare_matrices.h"
#include "test_utils/random_configurations.h"

namespace lynxstack::control {
namespace {

constexpr double kG = 9.81;

// The bodies' centres of mass and masses, and their frames' rotations.
struct Body {
  double mass;
  Eigen::Vector3d p;
  Eigen::Matrix3d R;
};

std::vector<Body> Bodies(const LynxModel& m, const JointVector& q) {
  const LynxFramePoses f = ForwardKinematicsAllFrames(m, q);
  std::vector<Body> out;
  for (int i = 0; i < kNumArmJoints; ++i) {
    out.push_back({m.link_mass_kg, f.X_BF[i + 1] * m.link_com_m[i], f.X_BF[i + 1].linear()});
  }
  out.push_back({2 * m.gripper.finger_mass_kg,
                 f.X_BF[kNumArmJoints] * Eigen::Vector3d(0, 0, m.finger_com_z_E_m),
                 f.X_BF[kNumArmJoints].linear()});
  return out;
}

double PotentialEnergy(const LynxModel& m, const JointVector& q) {
  double v = 0.0;
  for (const Body& b : Bodies(m, q)) v += b.mass * kG * b.p.z();
  return v;
}

// Kinetic energy at (q, qd): each body's centre velocity and angular
// velocity by central differences of the kinematics along qd.
double KineticEnergy(const LynxModel& m, const JointVector& q, const JointVector& qd) {
  const double h = 1e-6;
  const std::vector<Body> a = Bodies(m, q - h * qd), b = Bodies(m, q + h * qd);
  double ke = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Eigen::Vector3d v = (b[i].p - a[i].p) / (2 * h);
    ke += 0.5 * a[i].mass * v.squaredNorm();
    if (i < std::size_t(kNumArmJoints)) {
      const Eigen::AngleAxisd dR(b[i].R * a[i].R.transpose());
      const Eigen::Vector3d w = dR.axis() * dR.angle() / (2 * h);
      ke += 0.5 * m.link_inertia_kg_m2 * w.squaredNorm();
    }
  }
  return ke;
}

TEST(InverseDynamics, GravityIsTheGradientOfThePotentialEnergy) {
  const LynxModel m = LynxModel::Al5d();
  RandomStream rng(11);
  for (int k = 0; k < 200; ++k) {
    const JointVector q = test::RandomConfiguration(m, rng);
    const JointVector g = InverseDynamics(m, q, JointVector::Zero(), JointVector::Zero(), kG);
    JointVector grad;
    for (int i = 0; i < kNumArmJoints; ++i) {
      JointVector d = JointVector::Zero();
      d[i] = 1e-6;
      grad[i] = (PotentialEnergy(m, q + d) - PotentialEnergy(m, q - d)) / 2e-6;
    }
    // Central differences of a smooth function at 1e-6: ~1e-9 N m.
    EXPECT_TRUE(test::CompareMatrices(g, grad, 1e-7)) << "q = " << q.transpose();
  }
}

TEST(InverseDynamics, InertiaIsSymmetricPositiveDefiniteAndGivesTheKineticEnergy) {
  const LynxModel m = LynxModel::Al5d();
  RandomStream rng(12);
  for (int k = 0; k < 200; ++k) {
    const JointVector q = test::RandomConfiguration(m, rng);
    const JointVector g = InverseDynamics(m, q, JointVector::Zero(), JointVector::Zero(), kG);
    Eigen::Matrix<double, kNumArmJoints, kNumArmJoints> M;
    for (int i = 0; i < kNumArmJoints; ++i) {
      M.col(i) = InverseDynamics(m, q, JointVector::Zero(), JointVector::Unit(i), kG) - g;
    }
    // The second differences inside InverseDynamics carry ~1e-6 m/s^2 of
    // rounding; M's entries are 1e-3 to 1e-1 kg m^2.
    EXPECT_TRUE(test::CompareMatrices(M, M.transpose(), 1e-6));
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<decltype(M)>(0.5 * (M + M.transpose()))
                  .eigenvalues()
                  .minCoeff(),
              0.0);
    JointVector qd;
    for (int i = 0; i < kNumArmJoints; ++i) qd[i] = rng.Uniform(-3.0, 3.0);
    EXPECT_NEAR(0.5 * qd.dot(M * qd), KineticEnergy(m, q, qd),
                1e-6 * (1 + KineticEnergy(m, q, qd)));
  }
}

TEST(InverseDynamics, VelocityTermsBalanceTheKineticEnergy) {
  // Power balance at qdd = 0: the efforts beyond gravity do the work that
  // changes the kinetic energy along q(t) = q0 + qd t, qd^T (tau - g) =
  // d KE / dt. The angular Jdot qd terms are left out by design (of the
  // order of I |qd|^2, 1e-3 kg m^2 at up to 2 rad/s), hence the tolerance.
  const LynxModel m = LynxModel::Al5d();
  RandomStream rng(13);
  for (int k = 0; k < 100; ++k) {
    const JointVector q = test::RandomConfiguration(m, rng);
    JointVector qd;
    for (int i = 0; i < kNumArmJoints; ++i) qd[i] = rng.Uniform(-2.0, 2.0);
    const JointVector g = InverseDynamics(m, q, JointVector::Zero(), JointVector::Zero(), kG);
    const JointVector tau = InverseDynamics(m, q, qd, JointVector::Zero(), kG);
    const double h = 1e-5;
    const double dke =
        (KineticEnergy(m, q + h * qd, qd) - KineticEnergy(m, q - h * qd, qd)) / (2 * h);
    EXPECT_NEAR(qd.dot(tau - g), dke, 2e-2 * (1 + std::abs(dke)));
  }
}

}  // namespace
}  // namespace lynxstack::control
