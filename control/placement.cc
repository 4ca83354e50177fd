#include "lynxstack/control/placement.h"

#include <cmath>
#include <limits>

#include "lynxstack/control/grasp_geometry.h"
#include "lynxstack/core/cube_grasps.h"
#include "lynxstack/core/inverse_kinematics.h"

namespace lynxstack::control {

std::optional<PlacementChoice> ChoosePlacement(const LynxModel& model,
                                               const Eigen::Isometry3d& X_EC,
                                               const Eigen::Vector3d& p_B_target,
                                               double approach_height_m,
                                               const JointVector& q_reference) {
  std::optional<PlacementChoice> best;
  double best_cost = std::numeric_limits<double>::infinity();
  const auto consider = [&](Eigen::Matrix3d R_BE, bool stacking) {
    IkOptions ik;
    ik.q_reference = q_reference;
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() = p_B_target - R_BE * X_EC.translation();
    if (stacking) {
      // z_E must point from the base axis at the gripper's own centre, which
      // moves with the rotation: a fixed point, a few iterations (the block
      // is millimetres off the gripper centre, 0.3 m from the base).
      for (int k = 0; k < 4; ++k) {
        R_BE = StackingGripRotation(X.translation());
        X.translation() = p_B_target - R_BE * X_EC.translation();
      }
    }
    X.linear() = R_BE;
    const IkResult at = SolveIk(model, X, ik);
    if (!at.exact()) return;
    X.translation().z() += approach_height_m;
    if (!SolveIk(model, X, ik).exact()) return;
    PlacementChoice c;
    c.R_BE = R_BE;
    c.stacking_grip = stacking;
    c.white_up = WhiteFaceUp(R_BE * X_EC.linear());
    c.q = at.solutions.front();
    // White up first, then the nearest configuration.
    const double cost = (c.white_up ? 0.0 : 100.0) + (c.q - q_reference).norm();
    if (cost < best_cost) {
      best_cost = cost;
      best = c;
    }
  };
  // Gripper down at eight yaws (the block turns about the vertical only).
  for (int k = 0; k < 8; ++k) consider(TopGraspRotation(k * M_PI / 4), false);
  consider(StackingGripRotation(p_B_target), true);
  return best;
}

}  // namespace lynxstack::control
