// The tracker's per-track residual block (estimators/track_cost.h, internal):
// its Jacobian against central differences, and its cost against Ceres' own
// CauchyLoss applied sample by sample.
#include "track_cost.h"

#include <ceres/loss_function.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "lynxstack/estimators/turntable_model.h"
#include "yaw_mod_quarter.h"

namespace lynxstack::estimators::internal {
namespace {

using lynxstack::test::YawModQuarter;

struct Case {
  std::vector<TrackSample> samples;
  double global[4];
  double block[3];
};

// Samples near a track (noise of a few sigma, a fifth of them gross
// outliers of up to 5 cm, so the Cauchy loss is far from quadratic), and a
// parameter point near the truth. Yaw errors stay within 0.3 rad, away from
// the quarter-turn wrap where the residual jumps.
Case RandomCase(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::normal_distribution<double> n(0.0, 1.0);
  Case c;
  const double omega = 0.3 + 0.7 * (u(rng) + 1) / 2, cx = 0.01 * u(rng), cy = 0.01 * u(rng),
               h = 0.06;
  const double r = 0.02 + 0.06 * (u(rng) + 1) / 2, phi = M_PI * u(rng),
               psi = 0.7 * (u(rng) + 1) / 2;
  for (int k = 0; k < 30; ++k) {
    const double dt = -0.5 + k / 30.0;
    const double a = phi + omega * dt;
    const double out = (k % 5 == 0) ? 0.05 : 0.002;
    c.samples.push_back({dt,
                         {cx + r * std::cos(a) + out * u(rng), cy + r * std::sin(a) + out * u(rng),
                          h + 0.001 * n(rng)},
                         YawModQuarter(psi + omega * dt + 0.3 * u(rng))});
  }
  const double p[7] = {omega + 0.01 * u(rng), cx + 0.002 * u(rng), cy + 0.002 * u(rng),
                       h + 0.002 * u(rng),    r + 0.002 * u(rng),  phi + 0.02 * u(rng),
                       psi + 0.02 * u(rng)};
  for (int i = 0; i < 4; ++i) c.global[i] = p[i];
  for (int i = 0; i < 3; ++i) c.block[i] = p[4 + i];
  return c;
}

bool NearYawWrap(const Case& c) {
  for (const TrackSample& s : c.samples) {
    const double e = WrapQuarterTurn(c.block[2] + c.global[0] * s.dt_s - s.yaw_rad);
    if (std::abs(e) > M_PI / 4 - 0.01) return true;
  }
  return false;
}

TEST(TrackCost, JacobianMatchesCentralDifferences) {
  std::mt19937 rng(7);
  int checked = 0;
  for (int trial = 0; trial < 400; ++trial) {
    Case c = RandomCase(rng);
    if (NearYawWrap(c)) continue;
    const bool use_yaw = trial % 2 == 0;
    const double cauchy = trial % 4 < 2 ? 3.0 : 0.0;
    const TrackCost cost(c.samples, 1000.0, 180.0 / M_PI, use_yaw, cauchy);
    const int m = cost.num_residuals();
    const std::size_t mm = static_cast<std::size_t>(m);
    std::vector<double> res(mm), J0(mm * 4), J1(mm * 3);
    double* jac[2] = {J0.data(), J1.data()};
    const double* params[2] = {c.global, c.block};
    ASSERT_TRUE(cost.Evaluate(params, res.data(), jac));
    double scale = 0.0, worst = 0.0;
    for (int blk = 0; blk < 2; ++blk) {
      double* x = blk == 0 ? c.global : c.block;
      const int n = blk == 0 ? 4 : 3;
      for (int j = 0; j < n; ++j) {
        // Steps of ~1e-7 of each parameter's scale (rad, m): truncation
        // error ~h^2 |e'''| and rounding ~eps |e| / h both below 1e-5 of
        // the entries' size.
        const double h = 1e-7;
        std::vector<double> rp(mm), rm(mm);
        const double x0 = x[j];
        x[j] = x0 + h;
        cost.Evaluate(params, rp.data(), nullptr);
        x[j] = x0 - h;
        cost.Evaluate(params, rm.data(), nullptr);
        x[j] = x0;
        for (int i = 0; i < m; ++i) {
          const double fd = (rp[std::size_t(i)] - rm[std::size_t(i)]) / (2 * h);
          const double an = blk == 0 ? J0[std::size_t(i) * 4 + std::size_t(j)]
                                     : J1[std::size_t(i) * 3 + std::size_t(j)];
          scale = std::max(scale, std::abs(an));
          worst = std::max(worst, std::abs(fd - an));
        }
      }
    }
    EXPECT_LT(worst, 1e-5 * scale) << "trial " << trial;
    ++checked;
  }
  EXPECT_GT(checked, 390);
}

TEST(TrackCost, CostIsCeresCauchyLossSampleBySample) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    const Case c = RandomCase(rng);
    const double a = 3.0, ip = 1000.0, iy = 180.0 / M_PI;
    const TrackCost robust(c.samples, ip, iy, true, a);
    const TrackCost plain(c.samples, ip, iy, true, 0.0);
    std::vector<double> e(std::size_t(robust.num_residuals())), r(e.size());
    const double* params[2] = {c.global, c.block};
    robust.Evaluate(params, e.data(), nullptr);
    plain.Evaluate(params, r.data(), nullptr);
    const ceres::CauchyLoss loss(a);
    double expected = 0.0, got = 0.0;
    for (std::size_t k = 0; k < c.samples.size(); ++k) {
      double s = 0.0, q = 0.0;
      for (std::size_t i = 0; i < 4; ++i) {
        s += r[4 * k + i] * r[4 * k + i];
        q += e[4 * k + i] * e[4 * k + i];
      }
      double rho[3];
      loss.Evaluate(s, rho);
      EXPECT_NEAR(q, rho[0], 1e-12 * std::max(1.0, rho[0]));
      expected += rho[0];
      got += q;
    }
    EXPECT_NEAR(got, expected, 1e-12 * expected);
  }
}

// The series and the closed form meet at x = s / a^2 = 1e-4; g and g' are
// continuous there and g' matches central differences of g on both sides.
TEST(TrackCost, CauchyScaleIsSmoothAcrossTheSeriesSwitch) {
  const double a = 3.0;
  for (const double x : {1e-8, 1e-4, 0.999e-4, 1.001e-4, 1e-2, 1.0, 100.0}) {
    const double s = x * a * a;
    double g, dg, gp, dgp, gm, dgm;
    CauchySqrtScale(s, a, &g, &dg);
    EXPECT_NEAR(g * g * s, a * a * std::log1p(x), 1e-14 * std::max(s, 1e-300)) << x;
    const double h = 1e-4 * std::max(s, 1e-4);
    CauchySqrtScale(s + h, a, &gp, &dgp);
    CauchySqrtScale(std::max(0.0, s - h), a, &gm, &dgm);
    const double fd = (gp - gm) / (s + h - std::max(0.0, s - h));
    EXPECT_NEAR(dg, fd, 1e-6 * std::abs(dg) + 1e-9) << x;
  }
  double g_lo, dg_lo, g_hi, dg_hi;
  CauchySqrtScale(a * a * (1e-4 - 1e-12), a, &g_lo, &dg_lo);
  CauchySqrtScale(a * a * (1e-4 + 1e-12), a, &g_hi, &dg_hi);
  EXPECT_NEAR(g_lo, g_hi, 1e-12);
  EXPECT_NEAR(dg_lo, dg_hi, 1e-9 * std::abs(dg_lo));
}

}  // namespace
}  // namespace lynxstack::estimators::internal
