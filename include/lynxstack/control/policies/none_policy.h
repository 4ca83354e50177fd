#pragma once

// The policy that plays nothing: the arm holds its start configuration,
// gripper open. It is still there, as an obstacle.

#include "lynxstack/control/policies/policy.h"

namespace lynxstack::control {

class NonePolicy final : public Policy {
 public:
  PolicyKind kind() const override { return PolicyKind::kNone; }
  JointCommand Step(const Observation&) override { return {}; }
  const PolicyStatistics& statistics() const override { return stats_; }

 private:
  PolicyStatistics stats_;
};

}  // namespace lynxstack::control
