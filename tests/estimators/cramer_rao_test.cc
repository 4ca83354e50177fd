#include "lynxstack/estimators/cramer_rao.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "lynxstack/core/random_stream.h"
#include "lynxstack/estimators/synthetic_log.h"

namespace lynxstack::estimators {
namespace {

TurntableEstimate Truth() {
  TurntableEstimate t;
  t.omega_rad_per_s = 0.6;
  t.center_m = {0.001, 0.002};
  t.height_m = 0.06;
  t.t_ref_s = 2.0;
  t.tracks = {{"cube_dynamic1", 0.07, 0.3, 0.1},
              {"cube_dynamic2", 0.05, 2.0, 0.4},
              {"cube_dynamic3", 0.02, -1.0, 1.2}};
  return t;
}

// With the centre known and positions only, the tangential information
// gives var(omega) = sigma^2 / (sum_i r_i^2 sum_k (t_k - tbar)^2) when the
// phases are free and t_ref = tbar.
TEST(CramerRao, ReducesToTheClosedFormWithAKnownCentre) {
  SyntheticLogSpec spec;
  spec.truth = Truth();
  spec.t_start_s = 0.0;
  spec.duration_s = 4.0;
  spec.rate_hz = 25.0;
  const SyntheticLog log = MakeSyntheticLog(spec, 1);
  TurntableFitOptions options;
  options.fixed_center_m = spec.truth.center_m;
  options.use_yaw = false;
  double tbar = 0.0;
  int n = 0;
  for (const BlockSample& s : log.samples) {
    if (s.name == "cube_dynamic1") {
      tbar += s.capture_time_s;
      ++n;
    }
  }
  tbar /= n;
  spec.truth.t_ref_s = tbar;
  double st2 = 0.0;
  for (const BlockSample& s : log.samples) {
    if (s.name == "cube_dynamic1") st2 += (s.capture_time_s - tbar) * (s.capture_time_s - tbar);
  }
  double sr2 = 0.0;
  for (const BlockTrack& t : spec.truth.tracks) sr2 += t.radius_m * t.radius_m;
  const double expected = options.position_sigma_m / std::sqrt(sr2 * st2);
  EXPECT_NEAR(OmegaCramerRaoStd(spec.truth, log.samples, options), expected, 1e-9 * expected);
}

// Each entry of the Fisher information against one from a Jacobian of the
// model by central differences (h = 1e-6; truncation ~h^2, rounding
// ~1e-16 / h relative: 1e-6 relative tolerance).
TEST(CramerRao, FisherInformationMatchesNumericJacobian) {
  const TurntableEstimate truth = Truth();
  SyntheticLogSpec spec;
  spec.truth = truth;
  spec.duration_s = 2.0;
  const std::vector<BlockSample> samples = MakeSyntheticLog(spec, 2).samples;
  TurntableFitOptions options;
  const Eigen::MatrixXd F = FisherInformation(truth, samples, options);
  // Residual vector as a function of the parameter vector, same order.
  const auto residuals = [&](const Eigen::VectorXd& x) {
    TurntableEstimate e = truth;
    e.omega_rad_per_s = x[0];
    e.center_m = {x[1], x[2]};
    e.height_m = x[3];
    for (std::size_t i = 0; i < e.tracks.size(); ++i) {
      e.tracks[i].radius_m = x[4 + 3 * int(i)];
      e.tracks[i].phase_rad = x[5 + 3 * int(i)];
      e.tracks[i].yaw_rad = x[6 + 3 * int(i)];
    }
    Eigen::VectorXd r(4 * samples.size());
    for (std::size_t k = 0; k < samples.size(); ++k) {
      const BlockTrack& t = *e.Find(samples[k].name);
      r.segment<3>(4 * long(k)) =
          e.Position(t, samples[k].capture_time_s) / options.position_sigma_m;
      // Unwrapped yaw: psi + omega dt.
      r[4 * long(k) + 3] =
          (t.yaw_rad + e.omega_rad_per_s * (samples[k].capture_time_s - e.t_ref_s)) /
          options.yaw_sigma_rad;
    }
    return r;
  };
  Eigen::VectorXd x(13);
  x << truth.omega_rad_per_s, truth.center_m.x(), truth.center_m.y(), truth.height_m, 0, 0, 0, 0, 0,
      0, 0, 0, 0;
  for (int i = 0; i < 3; ++i) {
    x[4 + 3 * i] = truth.tracks[std::size_t(i)].radius_m;
    x[5 + 3 * i] = truth.tracks[std::size_t(i)].phase_rad;
    x[6 + 3 * i] = truth.tracks[std::size_t(i)].yaw_rad;
  }
  Eigen::MatrixXd J(4 * samples.size(), 13);
  const double h = 1e-6;
  for (int j = 0; j < 13; ++j) {
    Eigen::VectorXd xp = x, xm = x;
    xp[j] += h;
    xm[j] -= h;
    J.col(j) = (residuals(xp) - residuals(xm)) / (2 * h);
  }
  const Eigen::MatrixXd F_num = J.transpose() * J;
  EXPECT_LT((F - F_num).cwiseAbs().maxCoeff(), 1e-6 * F.cwiseAbs().maxCoeff());
}

// The sparse propagation equals the dense J C J^T, with and without a
// fixed centre and yaw.
TEST(CramerRao, PropagateCovarianceEqualsDenseProduct) {
  const TurntableEstimate truth = Truth();
  for (int variant = 0; variant < 4; ++variant) {
    TurntableFitOptions options;
    if (variant & 1) options.fixed_center_m = Eigen::Vector2d(0.001, 0.002);
    options.use_yaw = (variant & 2) == 0;
    const int n = int(ModelJacobian(truth, 0, 0.0, options).cols());
    // A seeded random positive-definite covariance.
    RandomStream random(17 + std::uint64_t(variant));
    const Eigen::MatrixXd A =
        Eigen::MatrixXd::NullaryExpr(n, n, [&random]() { return random.Uniform(-1.0, 1.0); });
    const Eigen::MatrixXd C = A * A.transpose() + Eigen::MatrixXd::Identity(n, n);
    for (std::size_t track = 0; track < truth.tracks.size(); ++track) {
      for (const double t : {0.0, 1.3, 2.7}) {
        const Eigen::MatrixXd J = ModelJacobian(truth, track, t, options);
        const Eigen::MatrixXd dense = J * C * J.transpose();
        const Eigen::Matrix4d sparse = PropagateCovariance(truth, track, t, options, C);
        EXPECT_LT((sparse.topLeftCorner(J.rows(), J.rows()) - dense).cwiseAbs().maxCoeff(),
                  1e-12 * dense.cwiseAbs().maxCoeff());
        if (!options.use_yaw) {
          EXPECT_EQ(sparse.row(3).cwiseAbs().sum() + sparse.col(3).cwiseAbs().sum(), 0.0);
        }
      }
    }
  }
}

}  // namespace
}  // namespace lynxstack::estimators
