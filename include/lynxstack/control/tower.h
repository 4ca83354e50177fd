#pragma once

// The own tower as the sensing shows it: the blocks in the own goal's box,
// bottom to top, the top block's centre (where the next block goes: the
// seed report's 3.1.1), and how far the stack leans.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "lynxstack/control/block_memory.h"

namespace lynxstack::control {

struct TowerView {
  std::vector<std::string> blocks;  // bottom to top
  Eigen::Vector3d top_B = Eigen::Vector3d::Zero();     // the top block's centre
  Eigen::Vector3d bottom_B = Eigen::Vector3d::Zero();  // the bottom block's centre
  Eigen::Vector3d next_B = Eigen::Vector3d::Zero();    // where the next block's centre goes
  int next_layer = 1;  // 1 on the plate
  // The top block's centre from the bottom one's, horizontally (m).
  double lean_m = 0.0;
};

// The tower whose bottom is nearest `base_xy_B` (the goal's centre by
// default) in the own goal, from the blocks' averaged centres. Blocks in
// the box but not on that tower (more than half an edge off the block below
// or not one edge above it) are not counted in it. The next block goes on
// the top one, moved towards the bottom one's vertical by axis_pull of
// their horizontal offset, at most max_step_m.
TowerView ViewTower(const BlockMemory& memory, const Eigen::Vector2d& base_xy_B,
                    double axis_pull = 0.5, double max_step_m = 0.003);

// The own goal's centre on its plate, base frame.
Eigen::Vector3d GoalCenterB(Team team);

}  // namespace lynxstack::control
