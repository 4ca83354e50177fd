#include "lynxstack/ocp/quintic_segment.h"

namespace lynxstack::ocp {
namespace {

struct Basis {
  double h[4], dh[4], ddh[4];
};

Basis Hermite(double s) {
  const double s2 = s * s, s3 = s2 * s, s4 = s3 * s, s5 = s4 * s;
  Basis b;
  b.h[0] = 1 - 10 * s3 + 15 * s4 - 6 * s5;
  b.h[1] = s - 6 * s3 + 8 * s4 - 3 * s5;
  b.h[2] = 10 * s3 - 15 * s4 + 6 * s5;
  b.h[3] = -4 * s3 + 7 * s4 - 3 * s5;
  b.dh[0] = -30 * s2 + 60 * s3 - 30 * s4;
  b.dh[1] = 1 - 18 * s2 + 32 * s3 - 15 * s4;
  b.dh[2] = 30 * s2 - 60 * s3 + 30 * s4;
  b.dh[3] = -12 * s2 + 28 * s3 - 15 * s4;
  b.ddh[0] = -60 * s + 180 * s2 - 120 * s3;
  b.ddh[1] = -36 * s + 96 * s2 - 60 * s3;
  b.ddh[2] = 60 * s - 180 * s2 + 120 * s3;
  b.ddh[3] = -24 * s + 84 * s2 - 60 * s3;
  return b;
}

}  // namespace

SegmentPoint QuinticSegment::At(double s) const {
  const Basis b = Hermite(s);
  const double T = duration_s;
  SegmentPoint p;
  // q = q0 H0 + T v0 H1 + q1 H2 + T v1 H3
  p.q.value = q0 * b.h[0] + T * v0 * b.h[1] + q1 * b.h[2] + T * v1 * b.h[3];
  p.q.d_q0 = b.h[0];
  p.q.d_v0 = T * b.h[1];
  p.q.d_q1 = b.h[2];
  p.q.d_v1 = T * b.h[3];
  p.q.d_T = v0 * b.h[1] + v1 * b.h[3];
  // qd = (q0 H0' + q1 H2') / T + v0 H1' + v1 H3'
  p.qd.value = (q0 * b.dh[0] + q1 * b.dh[2]) / T + v0 * b.dh[1] + v1 * b.dh[3];
  p.qd.d_q0 = b.dh[0] / T;
  p.qd.d_v0 = b.dh[1];
  p.qd.d_q1 = b.dh[2] / T;
  p.qd.d_v1 = b.dh[3];
  p.qd.d_T = -(q0 * b.dh[0] + q1 * b.dh[2]) / (T * T);
  // qdd = (q0 H0'' + q1 H2'') / T^2 + (v0 H1'' + v1 H3'') / T
  p.qdd.value = (q0 * b.ddh[0] + q1 * b.ddh[2]) / (T * T) + (v0 * b.ddh[1] + v1 * b.ddh[3]) / T;
  p.qdd.d_q0 = b.ddh[0] / (T * T);
  p.qdd.d_v0 = b.ddh[1] / T;
  p.qdd.d_q1 = b.ddh[2] / (T * T);
  p.qdd.d_v1 = b.ddh[3] / T;
  p.qdd.d_T = -2.0 * (q0 * b.ddh[0] + q1 * b.ddh[2]) / (T * T * T) -
              (v0 * b.ddh[1] + v1 * b.ddh[3]) / (T * T);
  return p;
}

}  // namespace lynxstack::ocp
