#pragma once

// Internal to lynxstack::sim: the camera-like block sensor of SensingConfig.
// Frames are captured at the first physics step at or after each multiple of
// 1/rate (match clock), stamped with that step's time, perturbed, thinned by
// dropouts, and held until capture time + latency.

#include <cstdint>
#include <deque>
#include <vector>

#include "lynxstack/core/arm_io.h"
#include "lynxstack/core/course_world.h"
#include "lynxstack/core/random_stream.h"
#include "lynxstack/sim/sim_config.h"

namespace lynxstack::sim::internal {

class Camera {
 public:
  Camera(const SensingConfig& config, std::uint64_t seed);

  // Whether a frame is due at match time t_s.
  bool FrameDue(double t_s) const;
  // Captures the true poses at t_s (call when FrameDue).
  void Capture(double t_s, const std::vector<BlockState>& truth);
  // Samples whose delivery time is at or before t_s, oldest first.
  std::vector<BlockSample> Deliver(double t_s);

 private:
  SensingConfig config_;
  RandomStream rng_;
  std::int64_t next_frame_ = 0;
  struct Pending {
    double deliver_at_s;
    BlockSample sample;
  };
  std::deque<Pending> pending_;
};

}  // namespace lynxstack::sim::internal
