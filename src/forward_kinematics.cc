#include "lynxstack/core/forward_kinematics.h"

#include <cmath>

namespace lynxstack {

Eigen::Isometry3d DhTransform(const DhRow& row, double q_rad) {
  // Rz(theta) Tz(d) Tx(a) Rx(alpha), written out.
  const double theta = row.theta_offset_rad + q_rad;
  const double ct = std::cos(theta), st = std::sin(theta);
  const double ca = std::cos(row.alpha_rad), sa = std::sin(row.alpha_rad);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() << ct, -st * ca, st * sa,  //
      st, ct * ca, -ct * sa,            //
      0.0, sa, ca;
  X.translation() << row.a_m * ct, row.a_m * st, row.d_m;
  return X;
}

LynxFramePoses ForwardKinematicsAllFrames(const LynxModel& model, const JointVector& q) {
  LynxFramePoses frames;
  frames.X_BF[0] = Eigen::Isometry3d::Identity();
  for (int i = 0; i < kNumArmJoints; ++i) {
    frames.X_BF[i + 1] = frames.X_BF[i] * DhTransform(model.dh[i], q[i]);
  }
  return frames;
}

Eigen::Isometry3d EndEffectorPose(const LynxModel& model, const JointVector& q) {
  return ForwardKinematicsAllFrames(model, q).X_BF[kNumArmJoints];
}

LynxJacobian GeometricJacobian(const LynxModel& model, const JointVector& q) {
  const LynxFramePoses frames = ForwardKinematicsAllFrames(model, q);
  const Eigen::Vector3d p_BE = frames.X_BF[kNumArmJoints].translation();
  LynxJacobian J;
  for (int i = 0; i < kNumArmJoints; ++i) {
    const Eigen::Vector3d z = frames.X_BF[i].linear().col(2);
    const Eigen::Vector3d p = frames.X_BF[i].translation();
    J.block<3, 1>(0, i) = z.cross(p_BE - p);
    J.block<3, 1>(3, i) = z;
  }
  return J;
}

LynxJacobian TwistJacobianWrtQ(const LynxModel& model, const JointVector& q,
                               const JointVector& qdot) {
  const LynxFramePoses frames = ForwardKinematicsAllFrames(model, q);
  const Eigen::Vector3d p_E = frames.X_BF[kNumArmJoints].translation();
  std::array<Eigen::Vector3d, kNumArmJoints> z, o;
  for (int j = 0; j < kNumArmJoints; ++j) {
    z[j] = frames.X_BF[j].linear().col(2);
    o[j] = frames.X_BF[j].translation();
  }
  LynxJacobian D = LynxJacobian::Zero();
  for (int i = 0; i < kNumArmJoints; ++i) {
    const Eigen::Vector3d dp_E = z[i].cross(p_E - o[i]);
    for (int j = 0; j < kNumArmJoints; ++j) {
      Eigen::Vector3d dz = Eigen::Vector3d::Zero(), d_o = Eigen::Vector3d::Zero();
      if (i < j) {
        dz = z[i].cross(z[j]);
        d_o = z[i].cross(o[j] - o[i]);
      }
      D.block<3, 1>(0, i) += (dz.cross(p_E - o[j]) + z[j].cross(dp_E - d_o)) * qdot[j];
      D.block<3, 1>(3, i) += dz * qdot[j];
    }
  }
  return D;
}

}  // namespace lynxstack
