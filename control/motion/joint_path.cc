#include "lynxstack/control/motion/joint_path.h"

#include <algorithm>
#include <cmath>

namespace lynxstack::control {

JointPath JointPath::Hold(double t_s, const JointVector& q) {
  JointPath p;
  p.t_start_ = t_s;
  p.has_start_ = true;
  p.q_start_ = q;
  return p;
}

JointPath JointPath::StartingAt(double t_s, const JointVector& q, const JointVector& qd) {
  JointPath p = Hold(t_s, q);
  p.qd_start_ = qd;
  return p;
}

JointPath JointPath::FromPlan(const ocp::InterceptionPlan& plan) {
  JointPath p = Hold(plan.t0_s, plan.approach.q0);
  p.segments_ = {plan.approach, plan.descent};
  // The co-moving phase q_g + v_g (t - t_g) is the quintic with those ends:
  // zero end accelerations and matching end velocities make it exactly linear.
  ocp::QuinticSegment co_move;
  co_move.q0 = plan.descent.q1;
  co_move.v0 = plan.descent.v1;
  co_move.v1 = plan.descent.v1;
  co_move.q1 = plan.descent.q1 + plan.descent.v1 * plan.co_move_duration_s;
  co_move.duration_s = plan.co_move_duration_s;
  if (co_move.duration_s > 0.0) p.segments_.push_back(co_move);
  return p;
}

JointPath JointPath::FromPlan(const ocp::PointToPointPlan& plan) {
  JointPath p = Hold(plan.t0_s, plan.lift.q0);
  p.segments_ = {plan.lift, plan.transfer, plan.descent};
  return p;
}

void JointPath::Append(const JointVector& q1, const JointVector& v1, double duration_s) {
  ocp::QuinticSegment s;
  s.q0 = end_q();
  s.v0 = end_qd();
  s.q1 = q1;
  s.v1 = v1;
  s.duration_s = std::max(duration_s, 1e-3);
  segments_.push_back(s);
}

double JointPath::t_end_s() const {
  double t = t_start_;
  for (const ocp::QuinticSegment& s : segments_) t += s.duration_s;
  return t;
}

JointVector JointPath::end_q() const { return segments_.empty() ? q_start_ : segments_.back().q1; }

JointVector JointPath::end_qd() const {
  return segments_.empty() ? qd_start_ : segments_.back().v1;
}

void JointPath::Sample(double t_s, JointVector* q, JointVector* qd, JointVector* qdd) const {
  double t0 = t_start_;
  if (qdd != nullptr) qdd->setZero();
  qd->setZero();
  if (t_s <= t0 || segments_.empty()) {
    *q = q_start_;
    return;
  }
  for (const ocp::QuinticSegment& s : segments_) {
    if (t_s <= t0 + s.duration_s) {
      const ocp::SegmentPoint p = s.At((t_s - t0) / s.duration_s);
      *q = p.q.value;
      *qd = p.qd.value;
      if (qdd != nullptr) *qdd = p.qdd.value;
      return;
    }
    t0 += s.duration_s;
  }
  *q = segments_.back().q1;
}

double RestToRestDuration(const LynxModel& model, const JointVector& q0, const JointVector& q1,
                          const JointVector& acceleration_limits, double velocity_fraction) {
  // Peak speed of the quintic H2 blend: 15/8 |dq| / T; peak acceleration
  // 10 sqrt(3) / 3 |dq| / T^2 (at s = 1/2 -/+ sqrt(3)/6).
  const JointVector vmax = model.velocity_limits() * velocity_fraction;
  double T = 0.0;
  for (int i = 0; i < kNumArmJoints; ++i) {
    const double dq = std::abs(q1[i] - q0[i]);
    T = std::max(T, 1.875 * dq / vmax[i]);
    T = std::max(T, std::sqrt(5.7735 * dq / acceleration_limits[i]));
  }
  return T;
}

}  // namespace lynxstack::control
