#pragma once

// Checks shared by the planners' tests: a trajectory NLP's exact
// derivatives against central differences, and a trajectory's joint limits
// at a fine time step.

#include <cstdint>
#include <functional>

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

// The worst excess over the joint limits (0 if none) of a trajectory
// sampled every 1 ms from t0 + 1 ms to t1: position and velocity against
// the model's limits, the finite-difference acceleration over 1 ms against
// `acceleration_limits`.
struct JointLimitExcess {
  double position = 0.0, velocity = 0.0, acceleration = 0.0;
};
JointLimitExcess WorstJointLimitExcess(const std::function<void(double, JointVector*, JointVector*)>& sample,
                                       double t0, double t1, const JointVector& acceleration_limits);

}  // namespace lynxstack::test
