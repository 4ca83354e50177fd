#include "finger_clearance.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

#include "lynxstack/core/course_world.h"

namespace lynxstack::ocp {

double OpenFingerClearance(const GripperModel& gripper, double half_opening_m,
                           const Eigen::Vector2d& p_E, double psi, const Eigen::Vector2d& p_block) {
  // The neighbour's centre in the gripper's horizontal frame.
  const Eigen::Vector2d d = p_block - p_E;
  const double cx = std::cos(psi) * d.x() + std::sin(psi) * d.y();
  const double cy = -std::sin(psi) * d.x() + std::cos(psi) * d.y();
  const double x0 = half_opening_m, x1 = x0 + gripper.finger_thickness_m;
  const double half_width = gripper.finger_width_m / 2;
  const double radius = course::kBlockEdgeM / std::sqrt(2.0);
  double best = std::numeric_limits<double>::infinity();
  for (const double side : {1.0, -1.0}) {
    const double x = side * cx;  // the finger on this side at x in [x0, x1]
    const double dx = std::max({x0 - x, 0.0, x - x1});
    const double dy = std::max(std::abs(cy) - half_width, 0.0);
    best = std::min(best, std::hypot(dx, dy) - radius);
  }
  return best;
}

namespace {

using Quad = std::array<Eigen::Vector2d, 4>;  // counter-clockwise

// A rectangle [x0, x1] x [y0, y1] of a frame at p heading psi.
Quad Rectangle(const Eigen::Vector2d& p, double psi, double x0, double x1, double y0, double y1) {
  const Eigen::Rotation2Dd R(psi);
  return {p + R * Eigen::Vector2d(x0, y0), p + R * Eigen::Vector2d(x1, y0),
          p + R * Eigen::Vector2d(x1, y1), p + R * Eigen::Vector2d(x0, y1)};
}

double PointToSegment(const Eigen::Vector2d& x, const Eigen::Vector2d& a,
                      const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double s = std::clamp((x - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (x - (a + s * ab)).norm();
}

// Signed distance of two convex quadrilaterals: the largest gap between
// their projections on the four edge normals of each (separating axes);
// when none is positive they overlap (or touch) and that is returned,
// else the distance, which is between a vertex and an edge.
double QuadDistance(const Quad& a, const Quad& b) {
  double gap = -std::numeric_limits<double>::infinity();
  for (const auto& [p, q] : {std::pair<const Quad*, const Quad*>{&a, &b}, {&b, &a}}) {
    for (int i = 0; i < 4; ++i) {
      const Eigen::Vector2d e = (*p)[(i + 1) % 4] - (*p)[i];
      const Eigen::Vector2d n = Eigen::Vector2d(e.y(), -e.x()).normalized();  // outward
      double lowest = std::numeric_limits<double>::infinity();
      for (const Eigen::Vector2d& v : *q) lowest = std::min(lowest, n.dot(v - (*p)[i]));
      gap = std::max(gap, lowest);
    }
  }
  if (gap <= 0.0) return gap;
  double d = std::numeric_limits<double>::infinity();
  for (const auto& [p, q] : {std::pair<const Quad*, const Quad*>{&a, &b}, {&b, &a}}) {
    for (const Eigen::Vector2d& v : *p) {
      for (int i = 0; i < 4; ++i) d = std::min(d, PointToSegment(v, (*q)[i], (*q)[(i + 1) % 4]));
    }
  }
  return d;
}

}  // namespace

double FingerClearanceToCube(const GripperModel& gripper, double half_opening_m,
                             const Eigen::Vector2d& p_E, double psi, const Eigen::Vector2d& p_block,
                             double yaw_block) {
  const double h = course::kBlockEdgeM / 2;
  const Quad cube = Rectangle(p_block, yaw_block, -h, h, -h, h);
  const double x0 = half_opening_m, x1 = x0 + gripper.finger_thickness_m;
  const double w = gripper.finger_width_m / 2;
  return std::min(QuadDistance(Rectangle(p_E, psi, x0, x1, -w, w), cube),
                  QuadDistance(Rectangle(p_E, psi, -x1, -x0, -w, w), cube));
}

double CubeToCubeClearance(const Eigen::Vector2d& p_a, double yaw_a, const Eigen::Vector2d& p_b,
                           double yaw_b) {
  const double h = course::kBlockEdgeM / 2;
  return QuadDistance(Rectangle(p_a, yaw_a, -h, h, -h, h), Rectangle(p_b, yaw_b, -h, h, -h, h));
}

namespace internal {

double ClearanceToOthers(const GripperModel& gripper, double half_opening_m,
                         const Eigen::Vector3d& p_E, double psi,
                         const std::vector<const BlockMotion*>& others, double t_s) {
  constexpr double kTipBelowCentreM = 0.005;
  double best = std::numeric_limits<double>::infinity();
  for (const BlockMotion* other : others) {
    const Eigen::Vector3d c = other->Position(t_s);
    if (p_E.z() - kTipBelowCentreM > c.z() + course::kBlockEdgeM / 2 + 0.002) continue;
    best = std::min(best, FingerClearanceToCube(gripper, half_opening_m, p_E.head<2>(), psi,
                                                c.head<2>(), other->Yaw(t_s)));
  }
  return best;
}

}  // namespace internal
}  // namespace lynxstack::ocp
