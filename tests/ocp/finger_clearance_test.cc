// The open fingers' clearance to a neighbouring block (finger_clearance.h).

#include "finger_clearance.h"

#include <gtest/gtest.h>

#include <cmath>

#include "lynxstack/core/lynx_model.h"

namespace lynxstack::ocp {
namespace {

// The open fingers' footprint against a neighbour's circumscribed disc
// (finger_clearance.h), at hand-computed points: fingers from 23 to 28 mm
// along x_E, 16 mm wide; the disc's radius 10 sqrt(2) mm.
TEST(FingerClearance, RectangleToDiscDistances) {
  const GripperModel g;
  const double r = 0.01 * std::sqrt(2.0);
  const Eigen::Vector2d o(0.1, 0.2);
  // The target itself, at the centre: 23 mm to the inner faces.
  EXPECT_NEAR(OpenFingerClearance(g, g.open_half_width_m, o, 0.0, o), 0.023 - r, 1e-12);
  // Beyond a finger along x_E, on both sides.
  EXPECT_NEAR(OpenFingerClearance(g, g.open_half_width_m, o, 0.0, o + Eigen::Vector2d(0.05, 0)),
              0.05 - 0.028 - r, 1e-12);
  EXPECT_NEAR(OpenFingerClearance(g, g.open_half_width_m, o, 0.0, o - Eigen::Vector2d(0.05, 0)),
              0.05 - 0.028 - r, 1e-12);
  // In a finger's footprint: overlap by the radius.
  EXPECT_NEAR(
      OpenFingerClearance(g, g.open_half_width_m, o, 0.0, o + Eigen::Vector2d(0.025, 0.003)), -r,
      1e-12);
  // Along y_E: to the finger's corner.
  EXPECT_NEAR(OpenFingerClearance(g, g.open_half_width_m, o, 0.0, o + Eigen::Vector2d(0, 0.03)),
              std::hypot(0.023, 0.022) - r, 1e-12);
  // Turning the gripper a quarter turn swaps the two.
  EXPECT_NEAR(
      OpenFingerClearance(g, g.open_half_width_m, o, M_PI / 2, o + Eigen::Vector2d(0, 0.05)),
      0.05 - 0.028 - r, 1e-12);
}

}  // namespace
}  // namespace lynxstack::ocp
