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

LynxFramePoses ForwardKinematicsAllFrames(const LynxModel& model,
                                          const JointVector& q) {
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

}  // namespace lynxstack
