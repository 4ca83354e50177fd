#include "lynxstack/control/motion/servo.h"

#include <algorithm>

#include "lynxstack/control/motion/arm_dynamics.h"

namespace lynxstack::control {

JointServo::JointServo(const LynxModel& model, const ServoOptions& options)
    : model_(model), options_(options) {}

void JointServo::Reset(const JointVector& q_ref_in_effect, const JointVector& q_measured) {
  bias_.setZero();
  const JointVector g = InverseDynamics(model_, q_measured, JointVector::Zero(),
                                        JointVector::Zero(), options_.gravity_m_per_s2);
  for (int i = 0; i < kNumArmJoints; ++i) {
    const PidGains& k = model_.gains[i];
    const double i_term = std::clamp(g[i] - k.p * (q_ref_in_effect[i] - q_measured[i]),
                                     -k.integral_clamp, k.integral_clamp);
    integral_[i] = k.i > 0.0 ? i_term / k.i : 0.0;
  }
  last_q_ref_ = q_ref_in_effect;
}

JointVector JointServo::SetPoint(const JointVector& q_des, const JointVector& qd_des,
                                 const JointVector& qdd_des, const JointVector& q_measured,
                                 double dt_s) {
  // The PID integrated the last set-point's error over the period just gone.
  integral_ += (last_q_ref_ - q_measured) * dt_s;
  if (options_.bias && qd_des.cwiseAbs().maxCoeff() < options_.bias_max_speed_rad_per_s) {
    bias_ += options_.bias_gain_per_s * dt_s * (q_des - q_measured);
    bias_ = bias_.cwiseMax(-options_.bias_cap_rad).cwiseMin(options_.bias_cap_rad);
  }
  JointVector q_ref = q_des;
  if (options_.bias) q_ref += bias_;
  if (options_.lead || options_.feed_forward) {
    const JointVector tau = options_.feed_forward ? InverseDynamics(model_, q_des, qd_des, qdd_des,
                                                                    options_.gravity_m_per_s2)
                                                  : JointVector::Zero();
    for (int i = 0; i < kNumArmJoints; ++i) {
      const PidGains& g = model_.gains[i];
      if (options_.lead) q_ref[i] += g.d / g.p * qd_des[i];
      if (options_.feed_forward) {
        const double i_term = std::clamp(g.i * integral_[i], -g.integral_clamp, g.integral_clamp);
        q_ref[i] += (tau[i] - i_term) / g.p;
      }
    }
  }
  // The course's controller clamps set-points to the joint limits.
  q_ref = q_ref.cwiseMax(model_.lower_limits()).cwiseMin(model_.upper_limits());
  last_q_ref_ = q_ref;
  return q_ref;
}

}  // namespace lynxstack::control
