#pragma once

// Grasps of a cube by the AL5D's parallel gripper, and which of them the arm
// can reach.
//
// A grasp puts the end-effector origin (the gripper centre) at the cube's
// centre, with the finger-closing axis x_E along one of the cube's face
// normals, so the fingers squeeze two opposite faces.
//  - Top grasps: approach axis z_E straight down. x_E is one of the cube's
//    two horizontal axes or their negatives: four yaws, 90 degrees apart.
//  - Side grasps: z_E horizontal, pointing from the base axis to the cube
//    (the only horizontal approach in the arm's plane), x_E horizontal and
//    normal to it: two grasps, x_E = +/-(e_z x z_E).
// A grasp's misalignment is the angle between x_E and the face normal it
// should squeeze along: for a top grasp the cube's tilt (its most vertical
// axis against e_z); for a side grasp the larger of the tilt and the yaw
// between x_E and the nearest horizontal face normal. A side grasp of a cube
// turned 45 degrees to the approach would close on its edges (the diagonal
// grip of the seed report) and is misaligned by pi/4.

#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "lynxstack/core/lynx_model.h"

namespace lynxstack {

enum class GraspKind { kTop, kSide };

const char* ToString(GraspKind kind);

struct CubeGrasp {
  GraspKind kind = GraspKind::kTop;
  // Top: k in 0..3, x_E = Rz(k pi/2) u with u the cube's first horizontal
  // axis. Side: 0 for x_E = e_z x z_E, 1 for its negative.
  int index = 0;
  Eigen::Isometry3d X_BE;  // target end-effector pose in the base frame
  double misalignment_rad = 0.0;
  JointVector q;  // one IK solution reaching X_BE exactly
};

struct CubeGraspOptions {
  // Grasps misaligned by more than this are dropped.
  double max_misalignment_rad = 10.0 * M_PI / 180.0;
  bool include_side_grasps = true;
  // IK solutions are ranked by distance to this configuration (zero if unset).
  std::optional<JointVector> q_reference;
};

// The end-effector rotation of a top grasp: approach axis z_E straight down,
// fingers closing along the horizontal direction at yaw (rad) in the frame
// the rotation is expressed in.
Eigen::Matrix3d TopGraspRotation(double yaw_rad);

// Every reachable, aligned grasp of the cube whose pose in the base frame is
// X_BC, one entry per (grasp, IK solution): top grasps first, then side
// grasps, each kind sorted by distance to q_reference. Empty if none.
std::vector<CubeGrasp> FeasibleCubeGrasps(const LynxModel& model, const Eigen::Isometry3d& X_BC,
                                          const CubeGraspOptions& options = {});

}  // namespace lynxstack
