#pragma once

// Setting a turntable block down on the own static platforms, to stack it
// later: while the opponent races for the turntable's blocks each one taken
// counts twice (the points it brings, the points the opponent does not
// get), and a block parked next to the table is taken faster than one
// carried to the tower. Parked, it is picked up again when the turntable is
// empty and stacked above the statics (the seed report's 3.1.2 plan: the
// dynamics first, the statics at the bottom, everything white face up).
//
// The put-down turns the white face to a side when it is up or down (the
// stacking grip: a quarter turn, the face at +y_E goes up), and keeps it on
// a side otherwise (gripper down); the block can then be taken from above
// with +y_E at its white face and placed with the stacking grip, white face
// up (grasp_geometry.h).

#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "lynxstack/control/belief/block_memory.h"
#include "lynxstack/control/skills/place_skill.h"
#include "lynxstack/core/lynx_model.h"

namespace lynxstack::control {

struct ParkingChoice {
  Eigen::Vector3d p_B = Eigen::Vector3d::Zero();  // the block's centre once down
  PlatformKind platform = PlatformKind::kStaticB;
  Eigen::Matrix3d R_BE = Eigen::Matrix3d::Identity();  // the gripper at the put-down
  bool stacking_grip = false;
  bool white_side = false;  // its white face on a side once down
};

// A free spot on the own static platforms (the block inside_edge_m or more
// inside the plate's edges; 35 mm from every block seen
// there, and out of the side-pick sweep, InSidePickSweep, of every own
// static that a top grasp does not reach, or would not 1 cm further out),
// 20 mm from every spot in avoid_B (where set-downs failed), reachable
// with the put-down grip and its approach point, clear of the plate, the
// gripper at the put-down and along its first retreat (up, and with the
// stacking grip back towards the base) 2 mm out of every other block's
// footprint up to its top (the stacking grip's palm is 37 mm behind the
// block at its height: a block parked behind it would be swept), and
// from which a top grasp with +y_E at the white face (its hover and lift)
// reaches the block again; white-side outcomes first, then the nearest
// configuration. nullopt if none.
std::optional<ParkingChoice> ChooseParking(const LynxModel& model, const Eigen::Isometry3d& X_EC,
                                           const BlockMemory& memory, const std::string& block,
                                           const JointVector& q_reference,
                                           const PlaceOptions& place,
                                           const std::vector<Eigen::Vector3d>& avoid_B = {},
                                           double inside_edge_m = 0.005);

}  // namespace lynxstack::control
