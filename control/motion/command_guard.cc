#include "lynxstack/control/motion/command_guard.h"

#include <cmath>

namespace lynxstack::control {

CommandGuard::CommandGuard(const LynxModel& model)
    : lower_rad_(model.lower_limits()),
      upper_rad_(model.upper_limits()),
      velocity_rad_per_s_(model.velocity_limits()),
      gripper_min_mm_(model.gripper.command_min_mm),
      gripper_max_mm_(model.gripper.command_max_mm) {
  // The course starts every arm under the set-point q = 0, gripper open.
  last_.q_ref = JointVector::Zero().cwiseMax(lower_rad_).cwiseMin(upper_rad_);
  last_.qd_ref.setZero();
  last_.gripper_mm = gripper_max_mm_;
}

JointCommand CommandGuard::Apply(const JointCommand& c) {
  const bool finite = c.q_ref.allFinite() && c.qd_ref.allFinite() && std::isfinite(c.gripper_mm);
  const bool within = finite && (c.q_ref.array() >= lower_rad_.array()).all() &&
                      (c.q_ref.array() <= upper_rad_.array()).all() &&
                      (c.qd_ref.array().abs() <= velocity_rad_per_s_.array()).all() &&
                      c.gripper_mm >= gripper_min_mm_ && c.gripper_mm <= gripper_max_mm_;
  if (within) {
    last_ = c;
    last_.qd_ref.setZero();
    return c;
  }
  ++(finite ? stats_.out_of_limit : stats_.non_finite);
  return last_;
}

}  // namespace lynxstack::control
