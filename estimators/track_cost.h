#pragma once

// Internal to lynxstack::estimators: all of one block's samples in a window
// as a single Ceres residual block, with its analytic Jacobian. The online
// tracker's cost: five residual blocks instead of one per sample, so Ceres'
// per-block bookkeeping (allocation, evaluation dispatch, autodiff) is paid
// five times per solve instead of 150.
//
// Sample k has the sigma-scaled residual of turntable_costs.h's PoseCost,
//   r_k = ((p_model(t_k) - p_k) / sigma_p, wrap(yaw_model(t_k) - yaw_k) / sigma_yaw)
// (the yaw row only with use_yaw). With a Cauchy scale a > 0 it enters as
//   e_k = g(s_k) r_k,   s_k = |r_k|^2,   g(s) = sqrt(rho(s) / s),
//   rho(s) = a^2 log(1 + s / a^2)          (ceres::CauchyLoss(a))
// so |e_k|^2 = rho(s_k): the objective is exactly the one of a residual
// block per sample under a CauchyLoss, and the Jacobian is the exact
// derivative of e_k,
//   de_k/dx = g J_k + 2 g'(s_k) r_k (r_k^T J_k).
// (Ceres would instead scale a per-sample block by sqrt(rho'), an IRLS
// approximation of the same objective; both have the same minimiser.)

#include <ceres/cost_function.h>

#include <Eigen/Core>
#include <vector>

namespace lynxstack::estimators::internal {

struct TrackSample {
  double dt_s;        // capture time - t_ref
  Eigen::Vector3d p;  // observed position, world, m
  double yaw_rad;     // observed cube yaw
};

// g(s) and g'(s) of the header comment for the Cauchy scale a (in the
// residual's units).
void CauchySqrtScale(double s, double a, double* g, double* dg_ds);

class TrackCost final : public ceres::CostFunction {
 public:
  // Parameter blocks: global = (omega, c_x, c_y, h), block = (r, phi, psi).
  // cauchy_scale <= 0: plain least squares.
  TrackCost(std::vector<TrackSample> samples, double inv_sigma_p, double inv_sigma_yaw,
            bool use_yaw, double cauchy_scale);

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  std::vector<TrackSample> samples_;
  double inv_sigma_p_;
  double inv_sigma_yaw_;
  bool use_yaw_;
  double cauchy_scale_;
};

}  // namespace lynxstack::estimators::internal
