#pragma once

// The own arm's measured configurations, one per control tick, for the last
// second: sensed block poses are stamped with their capture time, earlier
// than now by the sensing latency, and are compared with where the gripper
// was then.

#include <Eigen/Geometry>
#include <deque>
#include <utility>

#include "lynxstack/core/lynx_model.h"

namespace lynxstack::control {

class ArmHistory {
 public:
  explicit ArmHistory(double span_s = 1.0) : span_s_(span_s) {}
  void Add(double t_s, const JointVector& q);
  // The configuration at t (linear between ticks; the oldest or newest one
  // outside the span). Zero if nothing was added.
  JointVector At(double t_s) const;

 private:
  double span_s_;
  std::deque<std::pair<double, JointVector>> samples_;
};

}  // namespace lynxstack::control
