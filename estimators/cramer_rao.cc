#include "lynxstack/estimators/cramer_rao.h"

#include <cmath>
#include <limits>

#include <Eigen/Cholesky>

namespace lynxstack::estimators {

Eigen::MatrixXd ModelJacobian(const TurntableEstimate& e, std::size_t track, double t_s,
                              const TurntableFitOptions& options) {
  const bool fixed = options.fixed_center_m.has_value();
  const int per_block = options.use_yaw ? 3 : 2;
  const int global = fixed ? 2 : 4;  // omega, [c_x, c_y], h
  const int n = global + per_block * int(e.tracks.size());
  const int h_col = fixed ? 1 : 3;
  const BlockTrack& tr = e.tracks[track];
  const double dt = t_s - e.t_ref_s;
  const double a = tr.phase_rad + e.omega_rad_per_s * dt;
  const double ca = std::cos(a), sa = std::sin(a);
  const int b = global + per_block * int(track);
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(options.use_yaw ? 4 : 3, n);
  J(0, 0) = -tr.radius_m * sa * dt;
  J(1, 0) = tr.radius_m * ca * dt;
  if (!fixed) {
    J(0, 1) = 1.0;
    J(1, 2) = 1.0;
  }
  J(2, h_col) = 1.0;
  J(0, b) = ca;
  J(1, b) = sa;
  J(0, b + 1) = -tr.radius_m * sa;
  J(1, b + 1) = tr.radius_m * ca;
  if (options.use_yaw) {
    J(3, 0) = dt;
    J(3, b + 2) = 1.0;
  }
  return J;
}

Eigen::MatrixXd FisherInformation(const TurntableEstimate& truth,
                                  const std::vector<BlockSample>& samples,
                                  const TurntableFitOptions& options) {
  const int per_block = options.use_yaw ? 3 : 2;
  const int n = (options.fixed_center_m ? 2 : 4) + per_block * int(truth.tracks.size());
  Eigen::MatrixXd F = Eigen::MatrixXd::Zero(n, n);
  Eigen::Vector4d inv_sigma(1.0 / options.position_sigma_m, 1.0 / options.position_sigma_m,
                            1.0 / options.position_sigma_m, 1.0 / options.yaw_sigma_rad);
  for (const BlockSample& s : samples) {
    int track = -1;
    for (std::size_t i = 0; i < truth.tracks.size(); ++i) {
      if (truth.tracks[i].name == s.name) track = int(i);
    }
    if (track < 0) continue;
    const Eigen::MatrixXd J = ModelJacobian(truth, std::size_t(track), s.capture_time_s, options);
    // Each row of J is zero but in at most 7 columns: accumulate the outer
    // product of those only.
    for (Eigen::Index r = 0; r < J.rows(); ++r) {
      int cols[8];
      double vals[8];
      int k = 0;
      for (Eigen::Index i = 0; i < n && k < 8; ++i) {
        if (J(r, i) != 0.0) {
          cols[k] = int(i);
          vals[k++] = J(r, i) * inv_sigma[r];
        }
      }
      for (int a = 0; a < k; ++a) {
        for (int b = 0; b < k; ++b) F(cols[a], cols[b]) += vals[a] * vals[b];
      }
    }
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
