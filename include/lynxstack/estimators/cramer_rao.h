#pragma once

// The Cramer-Rao lower bound of the turntable model's parameters: the
// inverse of the Fisher information J^T J, J the Jacobian of the
// sigma-scaled residuals (turntable_fit.h) at the true parameters, for the
// sample times given. For Gaussian noise no unbiased estimator does better.
// With a known centre and positions only it reduces to
//   var(omega) >= sigma^2 / (sum_i r_i^2 * sum_k (t_k - tbar)^2)
// for equal sample times across blocks (tests check this).

#include <Eigen/Core>
#include <vector>

#include "lynxstack/core/course_world.h"
#include "lynxstack/estimators/turntable_fit.h"
#include "lynxstack/estimators/turntable_model.h"

namespace lynxstack::estimators {

// d(x, y, z, yaw)/d(parameters) of the model's prediction for one track at
// time t (unscaled; 4 rows, yaw last; without yaw, 3 rows), in the
// parameter order below.
Eigen::MatrixXd ModelJacobian(const TurntableEstimate& estimate, std::size_t track, double t_s,
                              const TurntableFitOptions& options);

// J C J^T for J = ModelJacobian(estimate, track, t_s, options) and C a
// covariance of the parameters: the covariance of (x, y, z, yaw) (without
// yaw the last row and column are zero). Uses J's sparsity (at most 4
// non-zeros a row).
Eigen::Matrix4d PropagateCovariance(const TurntableEstimate& estimate, std::size_t track,
                                    double t_s, const TurntableFitOptions& options,
                                    const Eigen::MatrixXd& covariance);

// Parameter order: omega, c_x, c_y (omitted with a fixed centre), h, then
// (r_i, phi_i, psi_i) per track in the truth's order (psi_i omitted without
// yaw). Samples of blocks without a track are ignored.
Eigen::MatrixXd FisherInformation(const TurntableEstimate& truth,
                                  const std::vector<BlockSample>& samples,
                                  const TurntableFitOptions& options);

// sqrt of the (0, 0) entry of the inverse Fisher information: the bound on
// the standard deviation of omega (rad/s). Infinity if the information is
// singular.
double OmegaCramerRaoStd(const TurntableEstimate& truth, const std::vector<BlockSample>& samples,
                         const TurntableFitOptions& options);

}  // namespace lynxstack::estimators
