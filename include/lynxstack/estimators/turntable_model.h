#pragma once

// The turntable model shared by the offline fit and the online tracker.
//
// Blocks ride a table turning at one rate omega (rad/s, positive
// counter-clockwise seen from above) about a vertical axis through the
// centre c = (c_x, c_y), block centres at one height h. Block i has a radius
// r_i, a phase phi_i and a yaw offset psi_i, all at the reference time
// t_ref:
//   p_i(t)   = (c_x + r_i cos(phi_i + omega (t - t_ref)),
//               c_y + r_i sin(phi_i + omega (t - t_ref)), h)
//   yaw_i(t) = psi_i + omega (t - t_ref)       (modulo pi/2)
// A cube's yaw is only defined modulo pi/2, whichever face is up: CubeYaw
// measures it from the block's most horizontal axis.

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "lynxstack/core/turntable_motion.h"

namespace lynxstack::estimators {

struct BlockTrack {
  std::string name;
  double radius_m = 0.0;
  double phase_rad = 0.0;  // at t_ref
  double yaw_rad = 0.0;    // at t_ref, modulo pi/2, in [0, pi/2)
};

struct TurntableEstimate {
  double omega_rad_per_s = 0.0;
  Eigen::Vector2d center_m = Eigen::Vector2d::Zero();
  double height_m = 0.0;
  double t_ref_s = 0.0;
  std::vector<BlockTrack> tracks;

  // The track of a block, or nullptr.
  const BlockTrack* Find(const std::string& name) const;
  // A track's motion (core/turntable_motion.h), in the world frame.
  TurntableMotion Motion(const BlockTrack& track) const;
  Eigen::Vector3d Position(const BlockTrack& track, double t_s) const;
  double Yaw(const BlockTrack& track, double t_s) const;  // in [0, pi/2)
};

// The yaw of a cube's pose modulo pi/2, in [0, pi/2): the heading of its most
// horizontal axis.
double CubeYaw(const Eigen::Matrix3d& R_WB);

// An angle wrapped to [-pi/4, pi/4): the difference of two cube yaws.
double WrapQuarterTurn(double angle_rad);

}  // namespace lynxstack::estimators
