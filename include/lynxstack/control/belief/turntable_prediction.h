#pragma once

// The turntable tracker's estimate of one block (world frame W) as the
// planner's BlockMotion in a robot's base frame B. X_BW is a rotation beta
// about z and a translation, so the circle keeps its radius and rate, its
// centre moves to X_BW c, and the phase and yaw both gain beta.

#include <Eigen/Geometry>

#include "lynxstack/estimators/turntable_model.h"
#include "lynxstack/ocp/block_motion.h"

namespace lynxstack::control {

ocp::TurntableBlockMotion BlockMotionInBase(const estimators::TurntableEstimate& estimate,
                                            const estimators::BlockTrack& track,
                                            const Eigen::Isometry3d& X_BW);

}  // namespace lynxstack::control
