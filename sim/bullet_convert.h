#pragma once

// Internal to lynxstack::sim: Eigen <-> Bullet (double precision).

#include <LinearMath/btTransform.h>

#include <Eigen/Geometry>

namespace lynxstack::sim::internal {

static_assert(sizeof(btScalar) == sizeof(double),
              "lynxstack links Bullet's double-precision build (bullet-float64)");

inline btVector3 ToBt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
inline Eigen::Vector3d ToEigen(const btVector3& v) { return {v.x(), v.y(), v.z()}; }

inline btMatrix3x3 ToBt(const Eigen::Matrix3d& R) {
  return btMatrix3x3(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1),
                     R(2, 2));
}

inline Eigen::Matrix3d ToEigen(const btMatrix3x3& m) {
  Eigen::Matrix3d R;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) R(r, c) = m[r][c];
  }
  return R;
}

inline btTransform ToBt(const Eigen::Isometry3d& X) {
  return btTransform(ToBt(Eigen::Matrix3d(X.linear())), ToBt(Eigen::Vector3d(X.translation())));
}

inline Eigen::Isometry3d ToEigen(const btTransform& t) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = ToEigen(t.getBasis());
  X.translation() = ToEigen(t.getOrigin());
  return X;
}

inline btQuaternion QuaternionOf(const Eigen::Matrix3d& R) {
  btQuaternion q;
  ToBt(R).getRotation(q);
  return q;
}

}  // namespace lynxstack::sim::internal
