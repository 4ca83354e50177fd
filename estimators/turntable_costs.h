#pragma once

// Internal to lynxstack::estimators: the Ceres cost functors of the
// turntable model (turntable_model.h), autodifferentiated. Parameter blocks:
// global = (omega, c_x, c_y, h), block = (r, phi, psi).

#include <ceres/jet.h>

#include <Eigen/Core>
#include <cmath>

namespace lynxstack::estimators::internal {

inline double ScalarPart(double x) { return x; }
template <typename T, int N>
double ScalarPart(const ceres::Jet<T, N>& x) {
  return x.a;
}

// (p_model(t) - p_obs) / sigma_p.
struct PositionCost {
  PositionCost(double dt_s, const Eigen::Vector3d& p_obs, double inv_sigma)
      : dt(dt_s), p(p_obs), s(inv_sigma) {}
  template <typename T>
  bool operator()(const T* g, const T* b, T* r) const {
    using std::cos;
    using std::sin;
    const T a = b[1] + g[0] * dt;
    r[0] = (g[1] + b[0] * cos(a) - p.x()) * s;
    r[1] = (g[2] + b[0] * sin(a) - p.y()) * s;
    r[2] = (g[3] - p.z()) * s;
    return true;
  }
  double dt;
  Eigen::Vector3d p;
  double s;
};

// WrapQuarterTurn(yaw_model(t) - yaw_obs) / sigma_yaw. The wrap subtracts a
// whole number of quarter turns chosen from the value: piecewise, its
// derivative is that of the unwrapped difference.
struct YawCost {
  YawCost(double dt_s, double yaw_obs, double inv_sigma) : dt(dt_s), yaw(yaw_obs), s(inv_sigma) {}
  template <typename T>
  bool operator()(const T* g, const T* b, T* r) const {
    const T e = b[2] + g[0] * dt - yaw;
    const double k = std::floor(ScalarPart(e) / (M_PI / 2) + 0.5);
    r[0] = (e - k * (M_PI / 2)) * s;
    return true;
  }
  double dt;
  double yaw;
  double s;
};

// Both at once: three position residuals and the yaw residual, one
// residual block per sample (the online tracker's, half the bookkeeping).
struct PoseCost {
  PoseCost(double dt_s, const Eigen::Vector3d& p_obs, double yaw_obs, double inv_sigma_p,
           double inv_sigma_yaw)
      : position(dt_s, p_obs, inv_sigma_p), yaw(dt_s, yaw_obs, inv_sigma_yaw) {}
  template <typename T>
  bool operator()(const T* g, const T* b, T* r) const {
    return position(g, b, r) && yaw(g, b, r + 3);
  }
  PositionCost position;
  YawCost yaw;
};

}  // namespace lynxstack::estimators::internal
