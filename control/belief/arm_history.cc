#include "lynxstack/control/belief/arm_history.h"

namespace lynxstack::control {

void ArmHistory::Add(double t_s, const JointVector& q) {
  samples_.emplace_back(t_s, q);
  while (samples_.size() > 2 && samples_.front().first < t_s - span_s_) samples_.pop_front();
}

JointVector ArmHistory::At(double t_s) const {
  if (samples_.empty()) return JointVector::Zero();
  if (t_s <= samples_.front().first) return samples_.front().second;
  for (std::size_t k = 1; k < samples_.size(); ++k) {
    const auto& [t1, q1] = samples_[k];
    if (t_s <= t1) {
      const auto& [t0, q0] = samples_[k - 1];
      const double w = t1 > t0 ? (t_s - t0) / (t1 - t0) : 1.0;
      return (1.0 - w) * q0 + w * q1;
    }
  }
  return samples_.back().second;
}

}  // namespace lynxstack::control
