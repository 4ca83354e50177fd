// The open fingers' clearance to a neighbouring block (finger_clearance.h).

#include "finger_clearance.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <vector>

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

// Against the neighbour's square (FingerClearanceToCube), at hand-computed
// points: fingers from 23 to 28 mm along x_E, 16 mm wide; the cube's half
// edge 10 mm.
TEST(FingerClearance, RectangleToSquareDistances) {
  const GripperModel g;
  const Eigen::Vector2d o(0.1, 0.2);
  const double w = g.open_half_width_m;
  // Face on, beyond a finger: 50 - 28 - 10 mm; turned 45 degrees the
  // corner is nearest, as the disc says.
  EXPECT_NEAR(FingerClearanceToCube(g, w, o, 0.0, o + Eigen::Vector2d(0.05, 0), 0.0),
              0.05 - 0.028 - 0.01, 1e-12);
  EXPECT_NEAR(FingerClearanceToCube(g, w, o, 0.0, o + Eigen::Vector2d(0.05, 0), M_PI / 4),
              OpenFingerClearance(g, w, o, 0.0, o + Eigen::Vector2d(0.05, 0)), 1e-12);
  // Along y_E, face on (the square over x in [-10, 10], y in [20, 40] mm):
  // corner to corner, from the finger's (23, 8) to the square's (10, 20).
  EXPECT_NEAR(FingerClearanceToCube(g, w, o, 0.0, o + Eigen::Vector2d(0, 0.03), 0.0),
              std::hypot(0.013, 0.012), 1e-12);
  // Overlapping a finger by 3 mm along x_E (the square from 25 mm): minus
  // the least overlap of the projections (3 mm across the finger's 5).
  EXPECT_NEAR(FingerClearanceToCube(g, w, o, 0.0, o + Eigen::Vector2d(0.035, 0), 0.0), -0.003,
              1e-12);
}

// The nearest distance of two convex polygons by brute force: points every
// 0.1 mm along both outlines.
double SampledDistance(const std::vector<Eigen::Vector2d>& a,
                       const std::vector<Eigen::Vector2d>& b) {
  const auto outline = [](const std::vector<Eigen::Vector2d>& p) {
    std::vector<Eigen::Vector2d> points;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Eigen::Vector2d e = p[(i + 1) % p.size()] - p[i];
      const int n = int(std::ceil(e.norm() / 1e-4));
      for (int k = 0; k < n; ++k) points.push_back(p[i] + (double(k) / n) * e);
    }
    return points;
  };
  double d = 1e9;
  for (const Eigen::Vector2d& x : outline(a)) {
    for (const Eigen::Vector2d& y : outline(b)) d = std::min(d, (x - y).norm());
  }
  return d;
}

std::vector<Eigen::Vector2d> Box(const Eigen::Vector2d& p, double psi, double x0, double x1,
                                 double y0, double y1) {
  const Eigen::Rotation2Dd R(psi);
  return {p + R * Eigen::Vector2d(x0, y0), p + R * Eigen::Vector2d(x1, y0),
          p + R * Eigen::Vector2d(x1, y1), p + R * Eigen::Vector2d(x0, y1)};
}

// 2000 seeded random placements of a neighbour around open fingers: the
// square's clearance is never less than the disc's (an overlap of the
// square is one of the disc), and at most the disc's radius less the half
// edge more; where they are apart it is the distance
// the outlines' sampled points give (to their spacing), on a twentieth.
TEST(FingerClearance, SquareClearanceBoundedByTheDiscAndMatchingBruteForce) {
  const GripperModel g;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const double h = 0.01, r = h * std::sqrt(2.0);
  int apart = 0;
  for (int k = 0; k < 2000; ++k) {
    const double w = g.HalfOpeningM(18.0 + 12.0 * U(rng));
    const Eigen::Vector2d p_E(0.1 * U(rng), 0.1 * U(rng));
    const double psi = M_PI * U(rng), yaw = M_PI * U(rng);
    const Eigen::Vector2d p = p_E + 0.05 * Eigen::Vector2d(U(rng), U(rng));
    const double square = FingerClearanceToCube(g, w, p_E, psi, p, yaw);
    const double disc = OpenFingerClearance(g, w, p_E, psi, p);
    if (disc >= 0.0) {
      EXPECT_GE(square, disc - 1e-12);
    }
    if (square < 0.0) {
      EXPECT_LT(disc, 0.0);  // the disc holds the square
    }
    EXPECT_LE(square, std::max(0.0, disc) + (r - h) + 1e-12);
    if (square > 1e-4 && k % 20 == 0) {  // brute force on a twentieth: it is slow
      ++apart;
      const std::vector<Eigen::Vector2d> cube = Box(p, yaw, -h, h, -h, h);
      const double x0 = w, x1 = w + g.finger_thickness_m, y = g.finger_width_m / 2;
      const double sampled = std::min(SampledDistance(Box(p_E, psi, x0, x1, -y, y), cube),
                                      SampledDistance(Box(p_E, psi, -x1, -x0, -y, y), cube));
      EXPECT_NEAR(square, sampled, 1e-4) << k;
    }
  }
  EXPECT_GT(apart, 25);
}

}  // namespace
}  // namespace lynxstack::ocp
