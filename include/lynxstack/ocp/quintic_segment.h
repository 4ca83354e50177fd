#pragma once

// A joint-space segment of duration T: per joint the quintic with given
// position and velocity at both ends and zero acceleration at both ends,
// in normalised time s = t / T:
//   q(s) = q0 H0(s) + T v0 H1(s) + q1 H2(s) + T v1 H3(s)
//   H0 = 1 - 10 s^3 + 15 s^4 - 6 s^5,   H1 = s - 6 s^3 + 8 s^4 - 3 s^5,
//   H2 = 10 s^3 - 15 s^4 + 6 s^5,       H3 = -4 s^3 + 7 s^4 - 3 s^5.
// Velocity and acceleration follow with 1/T and 1/T^2. Every sample comes
// with its derivatives with respect to the end values and T (at fixed s),
// which the trajectory optimiser needs exactly.

#include <Eigen/Core>

#include "lynxstack/core/lynx_model.h"

namespace lynxstack::ocp {

// Value and derivatives of one sample of q, qdot or qddot (same for every
// joint, each joint uses its own end values): d/dq0, d/dv0, d/dq1, d/dv1 are
// the scalar coefficients; d/dT is per joint.
struct SegmentSample {
  JointVector value;
  double d_q0 = 0.0, d_v0 = 0.0, d_q1 = 0.0, d_v1 = 0.0;
  JointVector d_T;
};

struct SegmentPoint {
  SegmentSample q, qd, qdd;
};

struct QuinticSegment {
  JointVector q0, v0, q1, v1;
  double duration_s = 1.0;

  // At normalised time s in [0, 1].
  SegmentPoint At(double s) const;
};

}  // namespace lynxstack::ocp
