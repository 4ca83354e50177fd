#include "lynxstack/control/motion/arm_dynamics.h"

#include <array>

#include "lynxstack/core/forward_kinematics.h"

namespace lynxstack::control {
namespace {

constexpr int kNumBodies = kNumArmJoints + 1;  // five links and the fingers

// Centres of mass of the bodies in the base frame.
std::array<Eigen::Vector3d, kNumBodies> Centres(const LynxModel& model, const JointVector& q) {
  const LynxFramePoses f = ForwardKinematicsAllFrames(model, q);
  std::array<Eigen::Vector3d, kNumBodies> c;
  for (int i = 0; i < kNumArmJoints; ++i) c[i] = f.X_BF[i + 1] * model.link_com_m[i];
  c[kNumArmJoints] = f.X_BF[kNumArmJoints] * Eigen::Vector3d(0.0, 0.0, model.finger_com_z_E_m);
  return c;
}

}  // namespace

JointVector InverseDynamics(const LynxModel& model, const JointVector& q, const JointVector& qd,
                            const JointVector& qdd, double gravity_m_per_s2) {
  constexpr double h = 1e-5;  // rad: central differences, error O(h^2)
  const auto c0 = Centres(model, q);
  // J_c columns and the directional second derivative along qd.
  std::array<Eigen::Matrix<double, 3, kNumArmJoints>, kNumBodies> J;
  for (int j = 0; j < kNumArmJoints; ++j) {
    JointVector dq = JointVector::Zero();
    dq[j] = h;
    const auto cp = Centres(model, q + dq), cm = Centres(model, q - dq);
    for (int b = 0; b < kNumBodies; ++b) J[b].col(j) = (cp[b] - cm[b]) / (2 * h);
  }
  const auto cp = Centres(model, q + h * qd), cm = Centres(model, q - h * qd);
  // Angular velocity Jacobian: column j is z_{j-1} (revolute joints).
  const LynxFramePoses f = ForwardKinematicsAllFrames(model, q);
  Eigen::Matrix<double, 3, kNumArmJoints> Jw;
  for (int j = 0; j < kNumArmJoints; ++j) Jw.col(j) = f.X_BF[j].linear().col(2);

  JointVector tau = JointVector::Zero();
  const Eigen::Vector3d g(0.0, 0.0, gravity_m_per_s2);
  for (int b = 0; b < kNumBodies; ++b) {
    const double m = b < kNumArmJoints ? model.link_mass_kg : 2.0 * model.gripper.finger_mass_kg;
    const Eigen::Vector3d a = J[b] * qdd + (cp[b] - 2.0 * c0[b] + cm[b]) / (h * h);
    tau += J[b].transpose() * (m * (a + g));
    if (b < kNumArmJoints) {
      // Body b turns with joints 0..b.
      Eigen::Matrix<double, 3, kNumArmJoints> Jwb = Jw;
      for (int j = b + 1; j < kNumArmJoints; ++j) Jwb.col(j).setZero();
      tau += Jwb.transpose() * (model.link_inertia_kg_m2 * (Jwb * qdd));
    }
  }
  return tau;
}

}  // namespace lynxstack::control
