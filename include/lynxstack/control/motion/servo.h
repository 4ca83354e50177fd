#pragma once

// Turns a desired joint motion into the set-points of the course's PID
// position controllers, which is all a policy may command (no velocity
// feed-forward: JointCommand::qd_ref stays zero, as in the course).
//
// The course's law per joint is tau = P (q_ref - q) - D qd + I_term, with
// I_term = clamp(I * integral of (q_ref - q), +/- clamp) (the course's gains).
// The servo chooses
//   q_ref = q_des + (D / P) qd_des + (tau_ff - I_est) / P + b,
// so that the law becomes P (q_des - q) + D (qd_des - qd) + tau_ff:
//  - lead (D / P) qd_des: a PD tracking law, no lag of D / P seconds;
//  - tau_ff = InverseDynamics(q_des, qd_des, qdd_des): the efforts the arm's
//    own dynamics need (gravity, inertia) from the course model's masses;
//  - I_est: the PID's integral term, which the servo tracks from the
//    set-points it sent and the positions it measured (the gains and clamp
//    are the course's);
//  - b: a slow outer integral of q_des - q (capped) for what the model
//    misses, integrated only while the desired motion is slow.
// Each correction can be turned off (ServoOptions), which gives the plain
// set-points of the course's command().

#include "lynxstack/core/lynx_model.h"

namespace lynxstack::control {

struct ServoOptions {
  bool lead = true;
  bool feed_forward = true;
  bool bias = true;
  double bias_gain_per_s = 3.0;
  double bias_cap_rad = 0.05;
  // The bias integrates only while every |qd_des| is below this.
  double bias_max_speed_rad_per_s = 0.3;
  double gravity_m_per_s2 = 9.81;
};

class JointServo {
 public:
  explicit JointServo(const LynxModel& model, const ServoOptions& options = {});

  // The set-point for the desired motion over the next control period,
  // given the measured positions now; dt_s is the control period. Call
  // Reset first.
  JointVector SetPoint(const JointVector& q_des, const JointVector& qd_des,
                       const JointVector& qdd_des, const JointVector& q_measured, double dt_s);
  // Starts the servo with the arm at rest at q_measured under the set-point
  // q_ref_in_effect (at the match start, the course's q = 0): the PID's
  // integral term is whatever balances the model's gravity there,
  // I_term = g(q) - P (q_ref - q), within its clamp.
  void Reset(const JointVector& q_ref_in_effect, const JointVector& q_measured);
  const JointVector& bias() const { return bias_; }

 private:
  LynxModel model_;
  ServoOptions options_;
  JointVector bias_ = JointVector::Zero();
  JointVector integral_ = JointVector::Zero();  // the PID's integral state, estimated
  JointVector last_q_ref_ = JointVector::Zero();
};

}  // namespace lynxstack::control
