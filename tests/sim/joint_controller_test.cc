#include "lynxstack/sim/joint_controller.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>

namespace lynxstack::sim {
namespace {

TEST(JointController, PidTermsAndSaturation) {
  const PidGains gains{50.0, 100.0, 3.0, 1.0};
  JointController c(gains, {-1.0, 1.0, 3.0, 10.0});
  // First step: P e + I (e dt) - D qd.
  EXPECT_NEAR(c.Update(0.1, 0.0, 0.0, 0.5, 0.001), 50 * 0.1 + 100 * 0.1 * 0.001 - 3 * 0.5, 1e-12);
  // The integral term saturates at the clamp (1 N m) but its state winds up.
  c.Reset();
  for (int k = 0; k < 1000; ++k) c.Update(0.01, 0.0, 0.0, 0.0, 0.001);  // i = 0.01 rad s
  EXPECT_NEAR(c.Update(0.0, 0.0, 0.0, 0.0, 0.001), 1.0, 1e-12);         // 100 * 0.01 clamped to 1
  // Effort limit.
  c.Reset();
  EXPECT_DOUBLE_EQ(c.Update(1.0, 0.0, 0.0, 0.0, 0.001), 10.0);
  EXPECT_DOUBLE_EQ(c.Update(-1.0, 0.0, 0.0, 0.0, 0.001), -10.0);
  // Beyond the velocity limit no effort that speeds the joint up.
  c.Reset();
  EXPECT_DOUBLE_EQ(c.Update(1.0, 0.0, 0.0, 3.5, 0.001), 0.0);
  EXPECT_LT(c.Update(-1.0, 0.0, 0.0, 3.5, 0.001), 0.0);
  // At a position limit none that pushes further out.
  c.Reset();
  EXPECT_DOUBLE_EQ(c.Update(2.0, 0.0, 1.0, 0.0, 0.001), 0.0);
  // Velocity feed-forward: D (qd_ref - qd).
  c.Reset();
  EXPECT_NEAR(c.Update(0.0, 2.0, 0.0, 0.0, 0.001), 6.0, 1e-12);
}

// One joint: (1 + dt k a) tau = u - k (qd + dt a0), k = D + P dt.
TEST(SolveImplicitEfforts, OneJointClosedForm) {
  JointController c({50.0, 0.0, 2.0, 0.0}, {});
  const double dt = 0.004, qd = 0.5, a = 400.0, a0 = -3.0;
  const JointLaw law = c.Linearize(0.1, 0.0, 0.0, qd, dt);
  EXPECT_NEAR(law.u, 50 * 0.1, 1e-12);
  const CoupledVector tau =
      SolveImplicitEfforts(&law, CoupledMatrix::Constant(1, 1, a), CoupledVector::Constant(1, a0),
                           CoupledVector::Constant(1, qd), dt);
  const double k = 2.0 + 50.0 * dt;
  EXPECT_NEAR(tau[0], (5.0 - k * (qd + dt * a0)) / (1.0 + dt * k * a), 1e-12);
}

// Seeded random arms of 7 coupled joints (A symmetric positive definite):
// every effort lies in its interval, none drives its joint past its velocity
// limit, and every effort at neither limit is its law at the velocity the
// step ends with, v+ = qd + dt (a0 + A tau).
TEST(SolveImplicitEfforts, RandomCoupledJointsObeyTheirLawsOrTheirLimits) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  int saturated = 0, capped = 0, free = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const int n = 7;
    CoupledMatrix B(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) B(i, j) = U(rng);
    const CoupledMatrix A = 50.0 * (B * B.transpose() + 0.1 * CoupledMatrix::Identity(n, n));
    CoupledVector a0(n), qd(n);
    std::array<JointLaw, 7> laws;
    for (int i = 0; i < n; ++i) {
      a0[i] = 5.0 * U(rng);
      qd[i] = 2.0 * U(rng);
      laws[std::size_t(i)] = {10.0 * U(rng), 50.0, 1.0 + 4.0 * std::abs(U(rng)),
                              -1.0 - 5.0 * std::abs(U(rng)), 1.0 + 5.0 * std::abs(U(rng))};
    }
    // Half the cases with velocity limits near the joints' speeds.
    const bool velocity_limited = trial % 2 == 1;
    for (auto& law : laws) {
      if (velocity_limited) law.velocity_limit = 0.5 + 2.0 * std::abs(U(rng));
    }
    const double dt = 0.001 + 0.004 * std::abs(U(rng));
    const CoupledVector tau = SolveImplicitEfforts(laws.data(), A, a0, qd, dt);
    const CoupledVector v_end = qd + dt * (a0 + A * tau);
    for (int i = 0; i < n; ++i) {
      const JointLaw& law = laws[std::size_t(i)];
      ASSERT_GE(tau[i], law.lower - 1e-12);
      ASSERT_LE(tau[i], law.upper + 1e-12);
      // No effort drives a joint past its velocity limit.
      if (tau[i] * v_end[i] > 1e-12) {
        ASSERT_LE(std::abs(v_end[i]), law.velocity_limit + 1e-9) << trial;
      }
      const bool at_bound = tau[i] <= law.lower + 1e-12 || tau[i] >= law.upper - 1e-12;
      const bool at_velocity_limit = std::abs(std::abs(v_end[i]) - law.velocity_limit) < 1e-9;
      if (at_bound || std::abs(tau[i]) < 1e-12) {
        ++saturated;
      } else if (at_velocity_limit) {
        ++capped;
      } else {
        ASSERT_NEAR(tau[i], law.u - (law.d + law.p * dt) * v_end[i], 1e-9) << trial;
        ++free;
      }
    }
  }
  // Every branch was exercised.
  EXPECT_GT(saturated, 1000);
  EXPECT_GT(capped, 300);
  EXPECT_GT(free, 1000);
}

// A light joint, D dt / I = 10: the explicit law diverges, the implicit one
// settles on its set-point without overshoot (the loop is overdamped).
TEST(SolveImplicitEfforts, StableWhereTheExplicitLawDiverges) {
  const double inertia = 1e-3, dt = 0.01;
  const PidGains gains{5.0, 0.0, 1.0, 0.0};
  JointController explicit_c(gains, {}), implicit_c(gains, {});
  double q_e = 0.0, v_e = 0.0, q_i = 0.0, v_i = 0.0, peak_i = 0.0;
  for (int k = 0; k < 200; ++k) {  // 2 s
    v_e += dt * explicit_c.Update(1.0, 0.0, q_e, v_e, dt) / inertia;
    q_e += dt * v_e;
    const JointLaw law = implicit_c.Linearize(1.0, 0.0, q_i, v_i, dt);
    const CoupledVector tau =
        SolveImplicitEfforts(&law, CoupledMatrix::Constant(1, 1, 1.0 / inertia),
                             CoupledVector::Zero(1), CoupledVector::Constant(1, v_i), dt);
    v_i += dt * tau[0] / inertia;
    q_i += dt * v_i;
    peak_i = std::max(peak_i, q_i);
  }
  EXPECT_GT(std::abs(q_e), 1e6);
  EXPECT_NEAR(q_i, 1.0, 1e-3);
  EXPECT_LT(peak_i, 1.0 + 1e-9);
}

}  // namespace
}  // namespace lynxstack::sim
