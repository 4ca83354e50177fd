#pragma once

// Seeded random joint configurations within the model's limits.

#include "lynxstack/core/lynx_model.h"
#include "lynxstack/core/random_stream.h"

namespace lynxstack::test {

inline JointVector RandomConfiguration(const LynxModel& model, RandomStream& rng) {
  JointVector q;
  for (int i = 0; i < kNumArmJoints; ++i) {
    q[i] = rng.Uniform(model.limits[i].lower_rad, model.limits[i].upper_rad);
  }
  return q;
}

}  // namespace lynxstack::test
