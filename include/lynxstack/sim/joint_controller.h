#pragma once

// The course's joint controllers: a ros_control JointPositionController (PID
// on the position error, D on the velocity error, no derivative kick) whose
// effort is then saturated as ros_control's EffortJointSaturationHandle does.
//
//   e      = q_ref - q
//   i     += e dt;      I-term = clamp(I i, -i_clamp, i_clamp)  (i itself is
//                       not clamped: control_toolbox's default, no antiwindup)
//   tau    = P e + I-term + D (qd_ref - qd)
//   tau    = clamp(tau, -effort_limit, effort_limit)
//   beyond the velocity limit (|qd| > v_max) no effort that would speed the
//   joint up further; at a position limit none that pushes further out.
//
// qd_ref is zero in the course (a pure position controller); lynxstack's own
// policies may feed a velocity forward. Units: rad, rad/s, N m for the arm
// joints; m, m/s, N for the fingers.

#include <limits>

#include "lynxstack/core/lynx_model.h"

namespace lynxstack::sim {

struct JointControllerLimits {
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  double velocity = std::numeric_limits<double>::infinity();
  double effort = std::numeric_limits<double>::infinity();
};

class JointController {
 public:
  JointController(const PidGains& gains, const JointControllerLimits& limits)
      : gains_(gains), limits_(limits) {}

  // The saturated effort for this physics step of length dt_s; advances the
  // integral state. With inverse_inertia > 0 (the joint's (M^-1)_jj) the
  // damping is taken implicitly, at the end-of-step velocity
  // qd + dt (M^-1)_jj tau, which divides the effort by 1 + D dt (M^-1)_jj:
  // stable at any step, where the explicit form needs D dt (M^-1)_jj < 2.
  double Update(double q_ref, double qd_ref, double q, double qd, double dt_s,
                double inverse_inertia = 0.0);

  void Reset() { integral_ = 0.0; }

 private:
  PidGains gains_;
  JointControllerLimits limits_;
  double integral_ = 0.0;
};

}  // namespace lynxstack::sim
