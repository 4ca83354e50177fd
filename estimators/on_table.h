#pragma once

// The one test of whether a block rides the turning table, used by the
// offline fit to choose its blocks (step (1) of turntable_fit.h) and by the
// online tracker to adopt a block it has not tracked yet.

#include <Eigen/Core>
#include <vector>

#include "lynxstack/estimators/turntable_fit_options.h"

namespace lynxstack::estimators::internal {

// A block's samples, in time order: capture times t_s, world positions p_W
// and cube yaws (turntable_model.h's CubeYaw). It is on the table if it
// travels or turns enough over them:
//   travel = 2 q90(|p_xy - median(p_xy)|)  > max(min_motion_m, 6 sigma_p), or
//   turn   = |slope of unwrapped yaw| (t_last - t_first) > min_motion_yaw_rad
// (the latter only if use_yaw). Travel is about the length of a short arc;
// the 90th percentile lets a tenth of the samples be outliers, so one bad
// frame of a block standing still does not make it move. The least-squares
// slope, not the last yaw less the first, makes the turn as robust. The
// noise alone spreads a still block's samples: their distances from the
// median are Rayleigh(sigma_p), whose 99th percentile is 3.03 sigma_p, so
// the travel must exceed 6 sigma_p too (at the camera's 1 mm, min_motion_m
// governs; at 5 mm, a still block spreads by 21 mm). The caller checks min_samples_per_block; at
// least one sample is needed.
bool IsOnTable(const std::vector<double>& t_s, const std::vector<Eigen::Vector3d>& p_W,
               const std::vector<double>& yaw_rad, const TurntableFitOptions& options);

}  // namespace lynxstack::estimators::internal
