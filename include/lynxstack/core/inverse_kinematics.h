#pragma once

// Analytic inverse kinematics of the Lynx AL5D.
//
// Geometry. Joint 1 turns the arm about the base z axis; joints 2, 3 and 4
// pitch within the vertical plane at azimuth q1; joint 5 rolls about the
// approach axis z_E. So the end-effector position p and approach axis z_E
// always lie in that plane: q1 follows from p (atan2(p_y, p_x), or that plus
// pi when the arm reaches back over its base), the wrist centre is
// w = p - d5 z_E, a two-link problem in the plane gives q2, q3 (two elbow
// branches), the approach pitch gives q4, and the finger axis x_E gives q5.
//
// A 5-joint arm cannot reach every orientation. For a target whose approach
// axis leaves the arm's plane, the reached orientation is the closest one in
// this lexicographic sense: z_E is the unit projection of the target's z axis
// onto the plane (the in-plane direction at the least angle to it), then x_E
// is the unit projection of the target's x axis onto the plane normal to
// that z_E. The position is always matched exactly or not at all.
//
// For every AL5D joint the limit interval is shorter than 2 pi, and q1's is
// shorter than pi, so there are at most two solutions (elbow branches) except
// on the base axis (p_x = p_y = 0), where q1 is chosen from the orientation
// and one representative of each branch is returned (`on_base_axis`).

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "lynxstack/core/lynx_model.h"

namespace lynxstack {

struct IkOptions {
  // A target orientation matched to within this angle counts as exact.
  double exact_tolerance_rad = 1e-6;
  // A solution up to this far outside a joint limit is accepted and clamped
  // into it (absorbs the rounding of targets computed at a limit).
  double limit_tolerance_rad = 1e-9;
  // Relative slack at the edge of the reachable workspace: a wrist centre at
  // most this much beyond full extension is treated as at full extension.
  double reach_tolerance = 1e-12;
  // |p_xy| (m) below which the target is on the base axis.
  double base_axis_tolerance_m = 1e-9;
  // A target rotation must be orthonormal to this tolerance (max entry of
  // R^T R - I); it is then replaced by the nearest rotation.
  double rotation_tolerance = 1e-6;
  // Solutions are sorted by Euclidean distance to this configuration
  // (nearest first); the zero (start) configuration if unset.
  std::optional<JointVector> q_reference;
};

enum class IkStatus {
  kExact,         // position and orientation matched; solutions non-empty
  kApproximate,   // position matched, orientation projected; solutions non-empty
  kUnreachable,   // no configuration within the limits reaches the position
  kInvalidInput,  // target not finite, or its rotation not a rotation
};

const char* ToString(IkStatus status);

struct IkResult {
  IkStatus status = IkStatus::kInvalidInput;
  std::string message;  // empty on success; says why otherwise
  // Every solution within the joint limits, nearest to q_reference first.
  std::vector<JointVector> solutions;
  // The pose every solution reaches: the target itself when exact, else the
  // target's position with its orientation projected as described above.
  // Meaningful unless status is kInvalidInput.
  Eigen::Isometry3d X_BE_reached = Eigen::Isometry3d::Identity();
  // Angle between the target orientation and the reached one (rad).
  double orientation_error_rad = 0.0;
  bool on_base_axis = false;

  bool exact() const { return status == IkStatus::kExact; }
  bool has_solution() const { return !solutions.empty(); }
};

// All IK solutions for the end-effector pose X_BE_target (in the base frame).
// Never throws; bad input gives kInvalidInput.
IkResult SolveIk(const LynxModel& model, const Eigen::Isometry3d& X_BE_target,
                 const IkOptions& options = {});

}  // namespace lynxstack
