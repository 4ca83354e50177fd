#pragma once

// Forward kinematics and the geometric Jacobian of the Lynx AL5D.
//
// Frames follow the course's standard DH table: frame 0 is the robot's base frame B
// (z up, x towards the arm's zero direction); frame i is attached to link i;
// frame 5 is the end-effector frame E, at the gripper centre, its z axis out
// of the gripper and its x axis the direction in which the fingers close.
// Frame 4's origin is the wrist centre.

#include <Eigen/Geometry>
#include <array>

#include "lynxstack/core/lynx_model.h"

namespace lynxstack {

// X_BF[i] is the pose of DH frame i in the base frame B; X_BF[0] = identity
// and X_BF[5] = X_BE.
struct LynxFramePoses {
  std::array<Eigen::Isometry3d, kNumArmJoints + 1> X_BF;
};

// The DH transform X_{i-1,i} of one joint for its joint position q_i (rad).
Eigen::Isometry3d DhTransform(const DhRow& row, double q_rad);

LynxFramePoses ForwardKinematicsAllFrames(const LynxModel& model, const JointVector& q);

// X_BE, the end-effector pose in the base frame.
Eigen::Isometry3d EndEffectorPose(const LynxModel& model, const JointVector& q);

// The geometric Jacobian of the end-effector origin, expressed in B:
//   [v_BE; w_BE] = J(q) * qdot,
// rows 0..2 the linear velocity of E's origin (m/s), rows 3..5 the angular
// velocity of E (rad/s). Column i is [z_{i-1} x (p_E - p_{i-1}); z_{i-1}],
// with z_{i-1}, p_{i-1} the axis and origin of DH frame i-1.
using LynxJacobian = Eigen::Matrix<double, 6, kNumArmJoints>;
LynxJacobian GeometricJacobian(const LynxModel& model, const JointVector& q);

// The derivative of the end-effector twist J(q) qdot with respect to q at a
// fixed qdot: column i is d(J(q) qdot)/dq_i. With z_j, o_j the axis and
// origin of DH frame j (which moves with joints 0..j-1):
//   dz_j/dq_i = z_i x z_j and do_j/dq_i = z_i x (o_j - o_i) for i < j, else 0;
//   dp_E/dq_i = z_i x (p_E - o_i).
LynxJacobian TwistJacobianWrtQ(const LynxModel& model, const JointVector& q,
                               const JointVector& qdot);

}  // namespace lynxstack
