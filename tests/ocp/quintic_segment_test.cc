// The quintic joint segment both planners are built of (quintic_segment.h):
// its boundary values, and its derivatives in the duration and in time
// against central differences.

#include "lynxstack/ocp/quintic_segment.h"

#include <gtest/gtest.h>

#include "test_utils/compare_matrices.h"

namespace lynxstack::ocp {
namespace {

TEST(QuinticSegment, BoundaryValuesAndDerivatives) {
  QuinticSegment s;
  s.q0 << 0.1, -0.2, 0.3, 0.0, 1.0;
  s.v0 << 1.0, 0.0, -1.0, 0.5, 0.0;
  s.q1 << -0.4, 0.5, 0.0, 1.0, -1.0;
  s.v1 << 0.0, 0.2, 0.0, -0.3, 2.0;
  s.duration_s = 0.8;
  const SegmentPoint a = s.At(0.0), b = s.At(1.0);
  EXPECT_TRUE(test::CompareMatrices(a.q.value, s.q0, 1e-15));
  EXPECT_TRUE(test::CompareMatrices(a.qd.value, s.v0, 1e-15));
  EXPECT_TRUE(test::CompareMatrices(a.qdd.value, JointVector::Zero(), 1e-14));
  EXPECT_TRUE(test::CompareMatrices(b.q.value, s.q1, 1e-14));
  EXPECT_TRUE(test::CompareMatrices(b.qd.value, s.v1, 1e-14));
  EXPECT_TRUE(test::CompareMatrices(b.qdd.value, JointVector::Zero(), 1e-13));
  // d/dT at fixed s against central differences (h = 1e-6).
  for (const double sk : {0.1, 0.37, 0.8}) {
    QuinticSegment p = s, m = s;
    p.duration_s += 1e-6;
    m.duration_s -= 1e-6;
    const SegmentPoint x = s.At(sk), xp = p.At(sk), xm = m.At(sk);
    EXPECT_TRUE(test::CompareMatrices(x.q.d_T, (xp.q.value - xm.q.value) / 2e-6, 1e-7));
    EXPECT_TRUE(test::CompareMatrices(x.qd.d_T, (xp.qd.value - xm.qd.value) / 2e-6, 1e-7));
    EXPECT_TRUE(test::CompareMatrices(x.qdd.d_T, (xp.qdd.value - xm.qdd.value) / 2e-6, 1e-6));
    // Velocity is the time derivative of position.
    const double ds = 1e-6;
    const JointVector dq =
        (s.At(sk + ds).q.value - s.At(sk - ds).q.value) / (2 * ds * s.duration_s);
    EXPECT_TRUE(test::CompareMatrices(x.qd.value, dq, 1e-7));
  }
}

}  // namespace
}  // namespace lynxstack::ocp
