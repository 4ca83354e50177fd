#include "lynxstack/control/tower.h"

#include <algorithm>
#include <cmath>

namespace lynxstack::control {

Eigen::Vector3d GoalCenterB(Team team) {
  return X_WBase(team).inverse() * FindPlatform(PlatformKind::kGoal, team).top_center_W;
}

TowerView ViewTower(const BlockMemory& memory, const Eigen::Vector2d& base_xy_B, double axis_pull,
                    double max_step_m) {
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
    if ((p.head<2>() - axis).norm() > (v.blocks.empty() ? 2.0 * edge : 0.5 * edge)) continue;
    if (std::abs(p.z() - z_expected) > 0.5 * edge) continue;
    if (v.blocks.empty()) v.bottom_B = p;
    v.blocks.push_back(b->name);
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
