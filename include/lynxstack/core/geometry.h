#pragma once

// Small rigid-body helpers on Eigen types. Poses are Eigen::Isometry3d and are
// named by frame in the Drake way: X_AB is the pose of frame B in frame A, so
// p_A = X_AB * p_B. All lengths in metres, angles in radians.

#include <Eigen/Geometry>

namespace lynxstack {

// Elementary rotations (right-handed, angle in rad).
Eigen::Matrix3d RotX(double angle_rad);
Eigen::Matrix3d RotY(double angle_rad);
Eigen::Matrix3d RotZ(double angle_rad);

// R = Rz(yaw) * Ry(pitch) * Rx(roll): the URDF/SDF "rpy" convention the course
// simulator used for spawning blocks.
Eigen::Matrix3d RotationFromRollPitchYaw(double roll_rad, double pitch_rad, double yaw_rad);

// The pose with rotation R and translation p.
Eigen::Isometry3d MakePose(const Eigen::Matrix3d& R, const Eigen::Vector3d& p);

// max |(R^T R - I)_ij|, and whether R is a proper rotation within `tolerance`
// (orthonormal to that tolerance and det(R) > 0).
double OrthonormalityError(const Eigen::Matrix3d& R);
bool IsRotation(const Eigen::Matrix3d& R, double tolerance);

// The rotation nearest to M in the Frobenius norm (polar decomposition by SVD,
// with the sign fixed so that det = +1).
Eigen::Matrix3d NearestRotation(const Eigen::Matrix3d& M);

// The angle of the relative rotation R_a^T R_b, in [0, pi]; robust near 0 and pi.
double RotationAngleBetween(const Eigen::Matrix3d& R_a, const Eigen::Matrix3d& R_b);

// Wraps an angle to (-pi, pi].
double WrapToPi(double angle_rad);

}  // namespace lynxstack
