#include "lynxstack/estimators/cramer_rao.h"

#include <Eigen/Cholesky>
#include <cmath>
#include <limits>

namespace lynxstack::estimators {

namespace {

// The non-zeros of ModelJacobian's rows: row i has n[i] entries (col, val).
struct SparseRows {
  int rows = 0;
  int n[4] = {0, 0, 0, 0};
  int col[4][4];
  double val[4][4];
  void Add(int row, int c, double v) {
    col[row][n[row]] = c;
    val[row][n[row]++] = v;
  }
};

SparseRows ModelRows(const TurntableEstimate& e, std::size_t track, double t_s,
                     const TurntableFitOptions& options) {
  const bool fixed = options.fixed_center_m.has_value();
  const int per_block = options.use_yaw ? 3 : 2;
  const int global = fixed ? 2 : 4;  // omega, [c_x, c_y], h
  const int h_col = fixed ? 1 : 3;
  const BlockTrack& tr = e.tracks[track];
  const double dt = t_s - e.t_ref_s;
  const double a = tr.phase_rad + e.omega_rad_per_s * dt;
  const double ca = std::cos(a), sa = std::sin(a);
  const int b = global + per_block * int(track);
  SparseRows J;
  J.rows = options.use_yaw ? 4 : 3;
  // x = c_x + r cos(a), y = c_y + r sin(a), z = h, yaw = psi + omega dt.
  J.Add(0, 0, -tr.radius_m * sa * dt);
  J.Add(1, 0, tr.radius_m * ca * dt);
  if (!fixed) {
    J.Add(0, 1, 1.0);
    J.Add(1, 2, 1.0);
  }
  J.Add(2, h_col, 1.0);
  J.Add(0, b, ca);
  J.Add(1, b, sa);
  J.Add(0, b + 1, -tr.radius_m * sa);
  J.Add(1, b + 1, tr.radius_m * ca);
  if (options.use_yaw) {
    J.Add(3, 0, dt);
    J.Add(3, b + 2, 1.0);
  }
  return J;
}

int ParameterCount(const TurntableEstimate& e, const TurntableFitOptions& options) {
  return (options.fixed_center_m ? 2 : 4) + (options.use_yaw ? 3 : 2) * int(e.tracks.size());
}

}  // namespace

Eigen::MatrixXd ModelJacobian(const TurntableEstimate& e, std::size_t track, double t_s,
                              const TurntableFitOptions& options) {
  const SparseRows rows = ModelRows(e, track, t_s, options);
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(rows.rows, ParameterCount(e, options));
  for (int r = 0; r < rows.rows; ++r) {
    for (int k = 0; k < rows.n[r]; ++k) J(r, rows.col[r][k]) += rows.val[r][k];
  }
  return J;
}

Eigen::Matrix4d PropagateCovariance(const TurntableEstimate& e, std::size_t track, double t_s,
                                    const TurntableFitOptions& options,
                                    const Eigen::MatrixXd& covariance) {
  const SparseRows J = ModelRows(e, track, t_s, options);
  Eigen::Matrix4d C = Eigen::Matrix4d::Zero();
  for (int i = 0; i < J.rows; ++i) {
    for (int j = 0; j < J.rows; ++j) {
      double c = 0.0;
      for (int a = 0; a < J.n[i]; ++a) {
        for (int b = 0; b < J.n[j]; ++b)
          c += J.val[i][a] * J.val[j][b] * covariance(J.col[i][a], J.col[j][b]);
      }
      C(i, j) = c;
    }
  }
  return C;
}

Eigen::MatrixXd FisherInformation(const TurntableEstimate& truth,
                                  const std::vector<BlockSample>& samples,
                                  const TurntableFitOptions& options) {
  const int n = ParameterCount(truth, options);
  Eigen::MatrixXd F = Eigen::MatrixXd::Zero(n, n);
  const double inv_sigma[4] = {1.0 / options.position_sigma_m, 1.0 / options.position_sigma_m,
                               1.0 / options.position_sigma_m, 1.0 / options.yaw_sigma_rad};
  for (const BlockSample& s : samples) {
    const BlockTrack* track = truth.Find(s.name);
    if (track == nullptr) continue;
    const SparseRows J =
        ModelRows(truth, std::size_t(track - truth.tracks.data()), s.capture_time_s, options);
    // F = sum over rows of the outer product of the row's non-zeros.
    for (int r = 0; r < J.rows; ++r) {
      const double w = inv_sigma[r] * inv_sigma[r];
      for (int a = 0; a < J.n[r]; ++a) {
        for (int b = 0; b < J.n[r]; ++b)
          F(J.col[r][a], J.col[r][b]) += w * J.val[r][a] * J.val[r][b];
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
