#pragma once

// Keep-outs for the skills' own moves (the planners have theirs): every
// obstacle is a vertical column, a disc of a radius around a point in the
// base frame's xy-plane, from the floor up to a top height. A move is clear
// when no point of the gripper (its palm and open fingers, as the
// simulator's boxes) and no wrist centre enters a column below its top plus
// a margin. Blocks, the tower and the turntable's blocks are columns; the
// plates are too low to matter above them.

#include <Eigen/Core>
#include <vector>

#include "lynxstack/control/motion/joint_path.h"
#include "lynxstack/core/lynx_model.h"

namespace lynxstack::control {

struct Column {
  Eigen::Vector2d center_B = Eigen::Vector2d::Zero();
  double radius_m = 0.0;
  double top_z_m = 0.0;
};

// Points of the gripper at q (base frame): the corners of the palm box and
// of both fingers' pads, open, and the wrist centre; with a held block at
// X_EC in the gripper frame, its corners too.
std::vector<Eigen::Vector3d> GripperPoints(const LynxModel& model, const JointVector& q,
                                           const Eigen::Isometry3d* X_EC_held = nullptr);

// The least height of a gripper point above the top of a column it is in,
// over the path on [t0, t1] sampled every dt; +infinity when no point is
// ever inside a column.
double PathClearance(const LynxModel& model, const JointPath& path, double t0_s, double t1_s,
                     const std::vector<Column>& columns,
                     const Eigen::Isometry3d* X_EC_held = nullptr, double dt_s = 0.02);

// The column a block at p_B makes: its circumscribed radius plus `margin`,
// its top.
Column BlockColumn(const Eigen::Vector3d& p_B_block, double margin_m);

}  // namespace lynxstack::control
