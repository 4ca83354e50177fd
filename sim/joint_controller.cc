#include "lynxstack/sim/joint_controller.h"

#include <algorithm>

namespace lynxstack::sim {

double JointController::Update(double q_ref, double qd_ref, double q, double qd,
                               double dt_s, double inverse_inertia) {
  const double error = q_ref - q;
  integral_ += error * dt_s;
  // As control_toolbox::Pid without its antiwindup option (the default):
  // the integral *term* is clamped, the integral state is not (it winds up,
  // as the course's did).
  double i_term = gains_.i * integral_;
  if (gains_.integral_clamp > 0.0) {
    i_term = std::clamp(i_term, -gains_.integral_clamp, gains_.integral_clamp);
  }
  double effort = gains_.p * error + i_term + gains_.d * (qd_ref - qd);
  if (inverse_inertia > 0.0) effort /= 1.0 + gains_.d * dt_s * inverse_inertia;
  double lo = -limits_.effort, hi = limits_.effort;
  if (qd > limits_.velocity) hi = std::min(hi, 0.0);
  if (qd < -limits_.velocity) lo = std::max(lo, 0.0);
  if (q >= limits_.upper) hi = std::min(hi, 0.0);
  if (q <= limits_.lower) lo = std::max(lo, 0.0);
  effort = std::clamp(effort, lo, hi);
  return effort;
}

}  // namespace lynxstack::sim
