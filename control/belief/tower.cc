#include "lynxstack/control/belief/tower.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace lynxstack::control {
namespace {

constexpr double kCornerOffsetM = 0.034;

}  // namespace

Eigen::Vector3d GoalCenterB(Team team) {
  return X_WBase(team).inverse() * FindPlatform(PlatformKind::kGoal, team).top_center_W;
}

std::vector<Eigen::Vector2d> TowerSitesB(Team team) {
  const Eigen::Vector2d c = GoalCenterB(team).head<2>();
  Eigen::Vector2d nearest = c;
  for (const double sx : {-1.0, 1.0}) {
    for (const double sy : {-1.0, 1.0}) {
      const Eigen::Vector2d corner = c + kCornerOffsetM * Eigen::Vector2d(sx, sy);
      if (nearest == c || corner.norm() < nearest.norm()) nearest = corner;
    }
  }
  return {c, nearest};
}

double TowerSiteRadiusM(std::size_t site) {
  return site == 0 ? 2.0 * course::kBlockEdgeM : 0.5 * course::kBlockEdgeM;
}

namespace {

// A block's footprint: the horizontal directions of its two most
// horizontal axes (its square's edge normals).
std::array<Eigen::Vector2d, 2> FootprintNormals(const Eigen::Matrix3d& R) {
  int vertical = 0;
  for (int i = 1; i < 3; ++i) {
    if (std::abs(R(2, i)) > std::abs(R(2, vertical))) vertical = i;
  }
  std::array<Eigen::Vector2d, 2> n;
  int k = 0;
  for (int i = 0; i < 3; ++i) {
    if (i != vertical) n[k++] = R.col(i).head<2>().normalized();
  }
  return n;
}

// Distance from p inside a block's footprint to its edges' lines (negative
// outside).
double InsideFootprint(const Eigen::Vector2d& p, const Eigen::Isometry3d& X_BC) {
  const Eigen::Vector2d d = p - X_BC.translation().head<2>();
  double least = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector2d& n : FootprintNormals(X_BC.linear())) {
    least = std::min(least, 0.5 * course::kBlockEdgeM - std::abs(d.dot(n)));
  }
  return least;
}

}  // namespace

double SquareYawRad(const Eigen::Matrix3d& R_BC) {
  const Eigen::Vector2d n = FootprintNormals(R_BC)[0];
  const double yaw = std::fmod(std::atan2(n.y(), n.x()), 0.5 * M_PI);
  return yaw < 0.0 ? yaw + 0.5 * M_PI : yaw;
}

double SquareYawDifferenceRad(double a_rad, double b_rad) {
  return std::abs(std::remainder(a_rad - b_rad, 0.5 * M_PI));
}

double StackMarginM(const std::vector<Eigen::Isometry3d>& X_BC) {
  double least = std::numeric_limits<double>::infinity();
  Eigen::Vector2d sum_above = Eigen::Vector2d::Zero();
  // From the top down: sum_above holds the blocks above interface k.
  for (std::size_t k = X_BC.size(); k-- > 1;) {
    sum_above += X_BC[k].translation().head<2>();
    const Eigen::Vector2d com = sum_above / double(X_BC.size() - k);
    least = std::min({least, InsideFootprint(com, X_BC[k - 1]), InsideFootprint(com, X_BC[k])});
  }
  return least;
}

TowerView ViewTower(const BlockMemory& memory, const Eigen::Vector2d& base_xy_B, double axis_pull,
                    double max_step_m, double bottom_radius_m) {
  const double edge = course::kBlockEdgeM;
  const double plate_z = GoalCenterB(memory.team()).z();
  std::vector<const RememberedBlock*> in_goal;
  for (const RememberedBlock& b : memory.blocks()) {
    if (b.place == BlockPlace::kOwnGoal) in_goal.push_back(&b);
  }
  std::sort(in_goal.begin(), in_goal.end(), [](const RememberedBlock* a, const RememberedBlock* b) {
    return a->X_BC.translation().z() < b->X_BC.translation().z();
  });
  TowerView v;
  // Walk up from the plate: each next block sits on the one below (centres
  // within half an edge horizontally, one edge higher).
  Eigen::Vector2d axis = base_xy_B;
  double z_expected = plate_z + 0.5 * edge;
  for (const RememberedBlock* b : in_goal) {
    const Eigen::Vector3d p = b->p_B_mean;
    if ((p.head<2>() - axis).norm() > (v.blocks.empty() ? bottom_radius_m : 0.5 * edge)) continue;
    if (std::abs(p.z() - z_expected) > 0.5 * edge) continue;
    if (v.blocks.empty()) v.bottom_B = p;
    v.blocks.push_back(b->name);
    Eigen::Isometry3d X = b->X_BC;
    X.translation() = p;
    v.X_BC.push_back(X);
    v.top_B = p;
    axis = p.head<2>();
    z_expected = p.z() + edge;
  }
  v.next_layer = int(v.blocks.size()) + 1;
  if (v.blocks.empty()) {
    v.next_B = Eigen::Vector3d(base_xy_B.x(), base_xy_B.y(), plate_z + 0.5 * edge);
  } else {
    // Above the top block, pulled back towards the tower's axis (the bottom
    // block's vertical) so that placement errors do not add up layer by
    // layer into a lean; never more than max_step_m off the top block.
    Eigen::Vector2d step = axis_pull * (v.bottom_B - v.top_B).head<2>();
    if (step.norm() > max_step_m) step *= max_step_m / step.norm();
    v.next_B = v.top_B + Eigen::Vector3d(step.x(), step.y(), edge);
    v.lean_m = (v.top_B - v.bottom_B).head<2>().norm();
  }
  return v;
}

}  // namespace lynxstack::control
