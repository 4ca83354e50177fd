#include "lynxstack/sim/joint_controller.h"

#include <gtest/gtest.h>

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
  EXPECT_NEAR(c.Update(0.0, 0.0, 0.0, 0.0, 0.001), 1.0, 1e-12);  // 100 * 0.01 clamped to 1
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

// Implicit damping divides the unsaturated effort by 1 + D dt (M^-1)_jj.
TEST(JointController, ImplicitDampingScalesTheEffort) {
  const PidGains gains{50.0, 0.0, 2.0, 0.0};
  JointController explicit_c(gains, {}), implicit_c(gains, {});
  const double e = explicit_c.Update(0.1, 0.0, 0.0, 0.5, 0.002);
  const double i = implicit_c.Update(0.1, 0.0, 0.0, 0.5, 0.002, 400.0);
  EXPECT_NEAR(e, 50 * 0.1 - 2 * 0.5, 1e-12);
  EXPECT_NEAR(i, e / (1.0 + 2.0 * 0.002 * 400.0), 1e-12);
}

}  // namespace
}  // namespace lynxstack::sim
