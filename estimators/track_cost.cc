#include "track_cost.h"

#include <cmath>
#include <utility>

#include "lynxstack/estimators/turntable_model.h"

namespace lynxstack::estimators::internal {

void CauchySqrtScale(double s, double a, double* g, double* dg_ds) {
  // With x = s / a^2: g^2 = f(x) = log(1 + x) / x, g' = f'(x) / (2 g a^2).
  const double a2 = a * a;
  const double x = s / a2;
  double f, df;
  if (x < 1e-4) {
    // Taylor series; the closed form loses digits to cancellation here. The
    // first omitted terms are x^4 / 5 and -5 x^4 / 6 (< 1e-16).
    f = 1.0 - x / 2 + x * x / 3 - x * x * x / 4;
    df = -0.5 + 2 * x / 3 - 0.75 * x * x + 0.8 * x * x * x;
  } else {
    const double l = std::log1p(x);
    f = l / x;
    df = (x / (1 + x) - l) / (x * x);
  }
  *g = std::sqrt(f);
  *dg_ds = df / (2 * *g * a2);
}

TrackCost::TrackCost(std::vector<TrackSample> samples, double inv_sigma_p, double inv_sigma_yaw,
                     bool use_yaw, double cauchy_scale)
    : samples_(std::move(samples)),
      inv_sigma_p_(inv_sigma_p),
      inv_sigma_yaw_(inv_sigma_yaw),
      use_yaw_(use_yaw),
      cauchy_scale_(cauchy_scale) {
  set_num_residuals(int(samples_.size()) * (use_yaw ? 4 : 3));
  mutable_parameter_block_sizes()->push_back(4);
  mutable_parameter_block_sizes()->push_back(3);
}

bool TrackCost::Evaluate(double const* const* parameters, double* residuals,
                         double** jacobians) const {
  const double* g = parameters[0];
  const double* b = parameters[1];
  const int m = use_yaw_ ? 4 : 3;
  const double ip = inv_sigma_p_, iy = inv_sigma_yaw_;
  double* J0 = jacobians != nullptr ? jacobians[0] : nullptr;
  double* J1 = jacobians != nullptr ? jacobians[1] : nullptr;
  for (std::size_t k = 0; k < samples_.size(); ++k) {
    const TrackSample& o = samples_[k];
    const double a = b[1] + g[0] * o.dt_s;
    const double c = std::cos(a), s = std::sin(a);
    Eigen::Vector4d r;
    r[0] = (g[1] + b[0] * c - o.p.x()) * ip;
    r[1] = (g[2] + b[0] * s - o.p.y()) * ip;
    r[2] = (g[3] - o.p.z()) * ip;
    r[3] = use_yaw_ ? WrapQuarterTurn(b[2] + g[0] * o.dt_s - o.yaw_rad) * iy : 0.0;
    // dr/d(omega, c_x, c_y, h, r, phi, psi), rows beyond m unused.
    Eigen::Matrix<double, 4, 7> Jr = Eigen::Matrix<double, 4, 7>::Zero();
    const bool want_jacobian = J0 != nullptr || J1 != nullptr;
    if (want_jacobian) {
      Jr(0, 0) = -b[0] * s * o.dt_s * ip;
      Jr(0, 1) = ip;
      Jr(0, 4) = c * ip;
      Jr(0, 5) = -b[0] * s * ip;
      Jr(1, 0) = b[0] * c * o.dt_s * ip;
      Jr(1, 2) = ip;
      Jr(1, 4) = s * ip;
      Jr(1, 5) = b[0] * c * ip;
      Jr(2, 3) = ip;
      if (use_yaw_) {
        Jr(3, 0) = o.dt_s * iy;
        Jr(3, 6) = iy;
      }
    }
    double* e = residuals + k * std::size_t(m);
    if (cauchy_scale_ > 0) {
      double scale, dscale;
      CauchySqrtScale(r.squaredNorm(), cauchy_scale_, &scale, &dscale);
      if (want_jacobian) {
        const Eigen::Matrix<double, 1, 7> rJ = r.transpose() * Jr;
        Jr = (scale * Jr + (2 * dscale) * r * rJ).eval();
      }
      r *= scale;
    }
    for (int i = 0; i < m; ++i) {
      e[i] = r[i];
      const std::size_t row = k * std::size_t(m) + std::size_t(i);
      if (J0 != nullptr) {
        for (int j = 0; j < 4; ++j) J0[row * 4 + std::size_t(j)] = Jr(i, j);
      }
      if (J1 != nullptr) {
        for (int j = 0; j < 3; ++j) J1[row * 3 + std::size_t(j)] = Jr(i, 4 + j);
      }
    }
  }
  return true;
}

}  // namespace lynxstack::estimators::internal
