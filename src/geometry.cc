#include "lynxstack/core/geometry.h"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

namespace lynxstack {

Eigen::Matrix3d RotX(double angle_rad) {
  return Eigen::AngleAxisd(angle_rad, Eigen::Vector3d::UnitX()).toRotationMatrix();
}

Eigen::Matrix3d RotY(double angle_rad) {
  return Eigen::AngleAxisd(angle_rad, Eigen::Vector3d::UnitY()).toRotationMatrix();
}

Eigen::Matrix3d RotZ(double angle_rad) {
  return Eigen::AngleAxisd(angle_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

Eigen::Matrix3d RotationFromRollPitchYaw(double roll_rad, double pitch_rad, double yaw_rad) {
  return RotZ(yaw_rad) * RotY(pitch_rad) * RotX(roll_rad);
}

Eigen::Isometry3d MakePose(const Eigen::Matrix3d& R, const Eigen::Vector3d& p) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R;
  X.translation() = p;
  return X;
}

double OrthonormalityError(const Eigen::Matrix3d& R) {
  return (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
}

bool IsRotation(const Eigen::Matrix3d& R, double tolerance) {
  if (!R.allFinite()) return false;
  return OrthonormalityError(R) <= tolerance && R.determinant() > 0.0;
}

Eigen::Matrix3d NearestRotation(const Eigen::Matrix3d& M) {
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0.0 ? -1.0 : 1.0;
  return svd.matrixU() * D * svd.matrixV().transpose();
}

double RotationAngleBetween(const Eigen::Matrix3d& R_a, const Eigen::Matrix3d& R_b) {
  // atan2 of (|axis * sin|, cos) stays accurate where acos((tr - 1)/2) loses
  // half its digits (near 0).
  const Eigen::Matrix3d R = R_a.transpose() * R_b;
  const double cos_angle = 0.5 * (R.trace() - 1.0);
  const Eigen::Vector3d axis_sin(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1));
  return std::atan2(0.5 * axis_sin.norm(), cos_angle);
}

double WrapToPi(double angle_rad) {
  // Fast paths for the common cases (std::remainder is slow); each step is
  // one correctly rounded subtraction, as remainder's result is for n = 1.
  if (angle_rad > -M_PI && angle_rad <= M_PI) return angle_rad;
  if (angle_rad > M_PI && angle_rad <= 3.0 * M_PI) {
    const double wrapped = angle_rad - 2.0 * M_PI;
    if (wrapped > -M_PI) return wrapped;
  }
  if (angle_rad <= -M_PI && angle_rad > -3.0 * M_PI) {
    const double wrapped = angle_rad + 2.0 * M_PI;
    if (wrapped <= M_PI) return wrapped;
  }
  double wrapped = std::remainder(angle_rad, 2.0 * M_PI);  // in [-pi, pi]
  if (wrapped <= -M_PI) wrapped += 2.0 * M_PI;
  return wrapped;
}

}  // namespace lynxstack
