#include "lynxstack/estimators/turntable_model.h"

#include <gtest/gtest.h>

#include <cmath>

#include "lynxstack/core/geometry.h"
#include "lynxstack/core/random_stream.h"

namespace lynxstack::estimators {
namespace {

// Whichever of the six faces is up and however the cube is turned about the
// vertical, CubeYaw recovers the turn modulo a quarter turn.
TEST(TurntableModel, CubeYawIsTheTurnModuloAQuarterWithAnyFaceUp) {
  RandomStream rng(3);
  for (int trial = 0; trial < 10000; ++trial) {
    const double roll = double(rng.UniformIndex(4)) * M_PI / 2;
    const double pitch = double(rng.UniformIndex(4)) * M_PI / 2;
    const double yaw = rng.Uniform(-10.0, 10.0);
    const Eigen::Matrix3d R = RotZ(yaw) * RotY(pitch) * RotX(roll);
    // A face-up cube turned by yaw: its horizontal axes are at yaw + k pi/2.
    const double measured = CubeYaw(R);
    EXPECT_GE(measured, 0.0);
    EXPECT_LT(measured, M_PI / 2);
    EXPECT_NEAR(WrapQuarterTurn(measured - yaw), 0.0, 1e-9) << roll << " " << pitch << " " << yaw;
  }
}

TEST(TurntableModel, WrapQuarterTurnAndPrediction) {
  EXPECT_NEAR(WrapQuarterTurn(M_PI / 2 + 0.1), 0.1, 1e-15);
  EXPECT_NEAR(WrapQuarterTurn(-M_PI / 4 - 0.01), M_PI / 4 - 0.01, 1e-15);
  TurntableEstimate e;
  e.omega_rad_per_s = 0.5;
  e.center_m = {0.01, 0.02};
  e.height_m = 0.06;
  e.t_ref_s = 1.0;
  e.tracks = {{"cube_dynamic1", 0.05, 0.0, 0.2}};
  const Eigen::Vector3d p = e.Position(e.tracks[0], 1.0 + M_PI);  // half a turn at 0.5 rad/s
  EXPECT_NEAR(p.x(), 0.01 + 0.05 * std::cos(M_PI / 2), 1e-15);
  EXPECT_NEAR(p.y(), 0.02 + 0.05, 1e-15);
  EXPECT_NEAR(e.Yaw(e.tracks[0], 1.0 + 1.0), std::fmod(0.2 + 0.5, M_PI / 2), 1e-15);
  EXPECT_EQ(e.Find("cube_dynamic9"), nullptr);
}

}  // namespace
}  // namespace lynxstack::estimators
