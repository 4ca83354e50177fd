#pragma once

// The own tower as the sensing shows it: the blocks in the own goal's box,
// bottom to top, the top block's centre (where the next block goes: the
// seed report's 3.1.1), and how far the stack leans.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "lynxstack/control/belief/block_memory.h"

namespace lynxstack::control {

struct TowerView {
  std::vector<std::string> blocks;                     // bottom to top
  Eigen::Vector3d top_B = Eigen::Vector3d::Zero();     // the top block's centre
  Eigen::Vector3d bottom_B = Eigen::Vector3d::Zero();  // the bottom block's centre
  Eigen::Vector3d next_B = Eigen::Vector3d::Zero();    // where the next block's centre goes
  int next_layer = 1;                                  // 1 on the plate
  // The top block's centre from the bottom one's, horizontally (m).
  double lean_m = 0.0;
  // The blocks bottom to top: averaged centres, latest rotations.
  std::vector<Eigen::Isometry3d> X_BC;
};

// The tower standing on the goal plate within bottom_radius_m of
// `base_xy_B` (horizontally) in the own goal, from the blocks' averaged
// centres. Blocks in the box but not on that tower (more than half an edge
// off the block below or not one edge above it) are not counted in it. The
// next block goes on the top one, moved towards the bottom one's vertical by
// axis_pull of their horizontal offset, at most max_step_m; on the plate at
// base_xy_B if there is no tower.
TowerView ViewTower(const BlockMemory& memory, const Eigen::Vector2d& base_xy_B,
                    double axis_pull = 0.5, double max_step_m = 0.003,
                    double bottom_radius_m = 2.0 * course::kBlockEdgeM);

// How far inside its support a stack of equal cubes (poses bottom to top,
// each a quarter-turn multiple in roll and pitch) is at its weakest
// interface (m): at the interface between blocks k and k+1, the centre of
// mass of the blocks above must lie on their contact patch, the
// intersection of the two blocks' square footprints; the margin is the
// least distance from it to the patch's edges' lines (the distance to the
// patch's boundary inside it; negative outside: the stack tips over there).
// The bottom block stands on a plate five edges wide, never the weakest;
// with fewer than two blocks there is no interface: +infinity.
double StackMarginM(const std::vector<Eigen::Isometry3d>& X_BC);

// The yaw of a cube's footprint square (the horizontal direction of its
// most horizontal axis), as an angle in [0, pi/2): a quarter turn maps the
// square onto itself. roll and pitch are taken to be quarter-turn multiples.
double SquareYawRad(const Eigen::Matrix3d& R_BC);
// How far apart two squares' yaws are, in [0, pi/4].
double SquareYawDifferenceRad(double a_rad, double b_rad);

// Where the own towers stand, in order of use (base frame, on the goal
// plate's top): the goal's centre, then the plate's corner nearest the base,
// 34 mm along both axes from the centre. A block there stays 2 mm inside
// the plate at any yaw. Beside a first tower taller than three blocks it is
// the only corner with a placement that comes down from above that tower
// (the stacking grip, its palm on the base's side, away from the tower).
std::vector<Eigen::Vector2d> TowerSitesB(Team team);
// How far from a site a tower's bottom block may be: the centre's first
// block may land anywhere near it; the corner's must be within half an edge.
double TowerSiteRadiusM(std::size_t site);

// The own goal's centre on its plate, base frame.
Eigen::Vector3d GoalCenterB(Team team);

}  // namespace lynxstack::control
