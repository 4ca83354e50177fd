#include "lynxstack/estimators/cramer_rao.h"

#include <cmath>
#include <limits>

#include <Eigen/Cholesky>

namespace lynxstack::estimators {

Eigen::MatrixXd FisherInformation(const TurntableEstimate& truth,
                                  const std::vector<BlockSample>& samples,
                                  const TurntableFitOptions& options) {
  const bool fixed = options.fixed_center_m.has_value();
  const int per_block = options.use_yaw ? 3 : 2;
  const int global = fixed ? 2 : 4;  // omega, [c_x, c_y], h
  const int n = global + per_block * int(truth.tracks.size());
  Eigen::MatrixXd F = Eigen::MatrixXd::Zero(n, n);
  const double sp = 1.0 / options.position_sigma_m, sy = 1.0 / options.yaw_sigma_rad;
  const int h_col = fixed ? 1 : 3;
  for (const BlockSample& s : samples) {
    int track = -1;
    for (std::size_t i = 0; i < truth.tracks.size(); ++i) {
      if (truth.tracks[i].name == s.name) track = int(i);
    }
    if (track < 0) continue;
    const BlockTrack& tr = truth.tracks[std::size_t(track)];
    const double dt = s.capture_time_s - truth.t_ref_s;
    const double a = tr.phase_rad + truth.omega_rad_per_s * dt;
    const double ca = std::cos(a), sa = std::sin(a);
    const int b = global + per_block * track;
    // Rows of J for this sample: d(residual)/d(parameter), residual scaled.
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(options.use_yaw ? 4 : 3, n);
    J(0, 0) = -tr.radius_m * sa * dt * sp;
    J(1, 0) = tr.radius_m * ca * dt * sp;
    if (!fixed) {
      J(0, 1) = sp;
      J(1, 2) = sp;
    }
    J(2, h_col) = sp;
    J(0, b) = ca * sp;
    J(1, b) = sa * sp;
    J(0, b + 1) = -tr.radius_m * sa * sp;
    J(1, b + 1) = tr.radius_m * ca * sp;
    if (options.use_yaw) {
      J(3, 0) = dt * sy;
      J(3, b + 2) = sy;
    }
    F.noalias() += J.transpose() * J;
  }
  return F;
}

double OmegaCramerRaoStd(const TurntableEstimate& truth, const std::vector<BlockSample>& samples,
                         const TurntableFitOptions& options) {
  const Eigen::MatrixXd F = FisherInformation(truth, samples, options);
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(F);
  if (ldlt.info() != Eigen::Success || !(ldlt.vectorD().minCoeff() > 0)) {
    return std::numeric_limits<double>::infinity();
  }
  Eigen::VectorXd e0 = Eigen::VectorXd::Zero(F.rows());
  e0[0] = 1.0;
  return std::sqrt(ldlt.solve(e0)[0]);
}

}  // namespace lynxstack::estimators
