#pragma once

// Checks shared by the planners' tests: a trajectory NLP's exact
// derivatives against central differences, and a trajectory's joint limits
// at a fine time step.

#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <vector>

#include "trajectory_nlp.h"

namespace lynxstack::test {

// At `points` seeded points (the 20 state variables in [-0.8, 0.8], T in
// [t_lo, t_hi]): entries outside the declared Jacobian structure are exactly
// zero, and the objective's gradient and every Jacobian entry match central
// differences (h = 1e-6; the functions are smooth with O(1) curvature in
// these units, so truncation is ~1e-12 and rounding ~1e-10: tolerance 1e-6
// relative to the entry's scale).
void ExpectExactDerivatives(const ocp::internal::TrajectoryNlp& nlp, std::uint64_t seed, int points,
                            double t_lo, double t_hi);

// With a mask of needed rows (the first half, at seeded points), every
// needed row of g and J is as without the mask, every row left out is the
// same or zero (a skipped sample block), and some block is skipped.
void ExpectMaskedRowsMatch(const ocp::internal::TrajectoryNlp& nlp, std::uint64_t seed, int points,
                           double t_lo, double t_hi);

// The worst excess over the joint limits (0 if none) of a trajectory
// sampled every 1 ms from t0 + 1 ms to t1: position and velocity against
// the model's limits, the finite-difference acceleration over 1 ms against
// `acceleration_limits`.
struct JointLimitExcess {
  double position = 0.0, velocity = 0.0, acceleration = 0.0;
};
JointLimitExcess WorstJointLimitExcess(
    const std::function<void(double, JointVector*, JointVector*)>& sample, double t0, double t1,
    const JointVector& acceleration_limits);

// The arm as volumes, for checks of the keep-outs the planners state for
// points: each link from joint to joint (shoulder to elbow, elbow to wrist
// centre, wrist centre to the palm's front, 32 mm behind the gripper
// centre) as a capsule of its box's
// circumscribed radius in the simulator (sim/lynx_multibody.cc: 21.6, 18.0
// and 17.0 mm), sampled every 5 mm, and the gripper (palm and open fingers)
// as the corners of its box in E: x_E within +/- 30 mm, y_E within
// +/- 12 mm, z_E from -42 mm (the palm's back) to +5 mm (the finger tips).
// Returns the points (base frame) and their radii (0 for corners).
struct ArmPoint {
  Eigen::Vector3d p;
  double radius_m;
};
std::vector<ArmPoint> ArmVolumePoints(const LynxModel& model, const JointVector& q);

// The lowest clearance of the arm's volume above a height over the
// turntable (points within its radius + their own of its centre, xy), in
// red's base frame: centre (0.2, 0.2), radius 0.1 m; by default its top,
// z = 0.05 m (0.07 m is the top of the blocks on it). Large where no point
// is over the table.
double ClearanceAboveTurntable(const LynxModel& model, const JointVector& q, double top_z = 0.05);

// The lowest clearance of the arm's volume to a vertical column (a tower:
// xy within `radius_m` of `center_xy`, z up to `top_z`): per point the
// larger of its horizontal and its vertical gap, less its radius.
double ClearanceToColumn(const LynxModel& model, const JointVector& q,
                         const Eigen::Vector2d& center_xy, double radius_m, double top_z);

}  // namespace lynxstack::test
