#pragma once

// Choosing how a held block goes onto the tower: gripper down (reachable up
// to layer 2 or 3 only: docs/ARCHITECTURE.md) or the stacking grip
// (grasp_geometry.h), whichever is reachable with its approach point and
// leaves the white face up, else whichever is reachable.

#include <Eigen/Geometry>
#include <cmath>
#include <optional>
#include <vector>

#include "lynxstack/control/motion/clearance.h"
#include "lynxstack/core/lynx_model.h"

namespace lynxstack::control {

struct PlacementChoice {
  Eigen::Matrix3d R_BE = Eigen::Matrix3d::Identity();  // the gripper at the target
  bool stacking_grip = false;
  bool white_up = false;  // the block's white face up once placed
  // How far the placed block's square is turned from the square_yaw_rad
  // asked for (0 when none was).
  double square_yaw_error_rad = 0.0;
  JointVector q;  // at the target
};

// A block turned more than this (about the vertical, from the block it is
// put on) makes a rocking tower in Bullet: a tower of eight as placed in a
// match (layers 19 to 27 degrees apart) swayed by itself, +/- 3 to 7 mm at
// the top over 10 s, where the same tower with its layers within 10 degrees
// of each other moved 0.02 mm, and within 20 degrees 0.6 mm
// (docs/ARCHITECTURE.md, "Bullet stacking"). Placements within it are
// preferred.
inline constexpr double kAlignedSquareYawRad = 10.0 * M_PI / 180.0;

// The gripper pose that puts a block held at X_EC (its pose in E) with its
// centre at p_B_target: gripper down at R_BE, or (stacking_grip) the
// stacking grip, whose z_E points from the base axis at the gripper's own
// centre, which moves with the rotation (a fixed point, a few iterations:
// the block is millimetres off the gripper centre, 0.3 m from the base).
Eigen::Isometry3d GripperPoseForBlock(const Eigen::Isometry3d& X_EC,
                                      const Eigen::Vector3d& p_B_target,
                                      const Eigen::Matrix3d& R_BE, bool stacking_grip);

// X_EC: the block's pose in the gripper frame (it keeps it while held).
// p_B_target: the block's centre on the tower, where it is let go
// release_gap_m above; approach_height_m: the approach point that far above
// must be reachable too (PlaceSkill's poses). q_reference ranks IK
// solutions. A grip whose palm or fingers would come within 2 mm of the
// plate under the target (plate_top_z_m, its footprint around the target's
// vertical) is not taken, nor one that enters a keep_clear column (another
// tower) anywhere on the straight descent from the approach point to the
// release, the held block included. square_yaw_rad: the yaw (tower.h,
// SquareYawRad) the placed block's square should have; the gripper-down
// yaws that give it are tried beside the usual eight. Chosen: white face up
// first, then within kAlignedSquareYawRad of square_yaw_rad, then the
// nearest configuration. nullopt if no grip reaches.
std::optional<PlacementChoice> ChoosePlacement(
    const LynxModel& model, const Eigen::Isometry3d& X_EC, const Eigen::Vector3d& p_B_target,
    double release_gap_m, double approach_height_m, const JointVector& q_reference,
    const Eigen::Vector3d& plate_center_B, const std::vector<Column>& keep_clear = {},
    std::optional<double> square_yaw_rad = std::nullopt);

}  // namespace lynxstack::control
