#include "lynxstack/control/skills/placement.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "lynxstack/control/belief/tower.h"
#include "lynxstack/control/motion/grasp_geometry.h"
#include "lynxstack/core/course_world.h"
#include "lynxstack/core/cube_grasps.h"
#include "lynxstack/core/inverse_kinematics.h"

namespace lynxstack::control {

Eigen::Isometry3d GripperPoseForBlock(const Eigen::Isometry3d& X_EC,
                                      const Eigen::Vector3d& p_B_target,
                                      const Eigen::Matrix3d& R_BE, bool stacking_grip) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R_BE;
  X.translation() = p_B_target - R_BE * X_EC.translation();
  if (stacking_grip) {
    for (int k = 0; k < 4; ++k) {
      X.linear() = StackingGripRotation(X.translation());
      X.translation() = p_B_target - X.linear() * X_EC.translation();
    }
  }
  return X;
}

std::optional<PlacementChoice> ChoosePlacement(
    const LynxModel& model, const Eigen::Isometry3d& X_EC, const Eigen::Vector3d& p_B_target,
    double release_gap_m, double approach_height_m, const JointVector& q_reference,
    const Eigen::Vector3d& plate_center_B, const std::vector<Column>& keep_clear,
    std::optional<double> square_yaw_rad) {
  const Eigen::Vector3d p_release = p_B_target + release_gap_m * Eigen::Vector3d::UnitZ();
  std::optional<PlacementChoice> best;
  double best_cost = std::numeric_limits<double>::infinity();
  const auto consider = [&](const Eigen::Matrix3d& R, bool stacking) {
    IkOptions ik;
    ik.q_reference = q_reference;
    Eigen::Isometry3d X = GripperPoseForBlock(X_EC, p_release, R, stacking);
    const Eigen::Matrix3d R_BE = X.linear();
    const IkResult at = SolveIk(model, X, ik);
    if (!at.exact()) return;
    // Clear of the plate under the target.
    const double half = 0.5 * course::kPlatformSizeM + 0.002;
    for (const Eigen::Vector3d& p : GripperPoints(model, at.solutions.front())) {
      const Eigen::Vector2d d = (p - plate_center_B).head<2>();
      if (std::abs(d.x()) < half && std::abs(d.y()) < half && p.z() < plate_center_B.z() + 0.002)
        return;
    }
    // Clear of the other towers from the approach point down (every 5 mm).
    if (!keep_clear.empty()) {
      const int n = std::max(1, int(std::ceil(approach_height_m / 0.005)));
      IkOptions near = ik;
      near.q_reference = at.solutions.front();
      for (int k = 0; k <= n; ++k) {
        Eigen::Isometry3d X_k = X;
        X_k.translation().z() += approach_height_m * k / n;
        const IkResult r = SolveIk(model, X_k, near);
        if (!r.exact()) return;
        for (const Eigen::Vector3d& p : GripperPoints(model, r.solutions.front(), &X_EC)) {
          for (const Column& c : keep_clear) {
            if ((p.head<2>() - c.center_B).norm() < c.radius_m && p.z() < c.top_z_m + 0.002) return;
          }
        }
      }
    }
    X.translation().z() += approach_height_m;
    if (!SolveIk(model, X, ik).exact()) return;
    PlacementChoice c;
    c.R_BE = R_BE;
    c.stacking_grip = stacking;
    c.white_up = WhiteFaceUp(R_BE * X_EC.linear());
    c.q = at.solutions.front();
    if (square_yaw_rad) {
      c.square_yaw_error_rad =
          SquareYawDifferenceRad(SquareYawRad(R_BE * X_EC.linear()), *square_yaw_rad);
    }
    // White up first, then aligned, then the nearest configuration.
    const double cost = (c.white_up ? 0.0 : 100.0) +
                        (c.square_yaw_error_rad > kAlignedSquareYawRad ? 50.0 : 0.0) +
                        (c.q - q_reference).norm();
    if (cost < best_cost) {
      best_cost = cost;
      best = c;
    }
  };
  // Gripper down at eight yaws (the block turns about the vertical only).
  for (int k = 0; k < 8; ++k) consider(TopGraspRotation(k * M_PI / 4), false);
  if (square_yaw_rad) {
    // SquareYawRad(RotZ(psi) R) = psi + SquareYawRad(R), modulo a quarter turn.
    const double psi0 = *square_yaw_rad - SquareYawRad(TopGraspRotation(0.0) * X_EC.linear());
    for (int m = 0; m < 4; ++m) consider(TopGraspRotation(psi0 + m * 0.5 * M_PI), false);
  }
  consider(StackingGripRotation(p_release), true);
  return best;
}

}  // namespace lynxstack::control
