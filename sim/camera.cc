#include "camera.h"

#include "lynxstack/core/geometry.h"

namespace lynxstack::sim::internal {
namespace {

// Slack on time comparisons: times are sums of 1 ms steps.
constexpr double kTimeSlack = 1e-9;

}  // namespace

Camera::Camera(const SensingConfig& config, std::uint64_t seed) : config_(config), rng_(seed) {}

bool Camera::FrameDue(double t_s) const {
  return t_s + kTimeSlack >= double(next_frame_) / config_.rate_hz;
}

void Camera::Capture(double t_s, const std::vector<BlockState>& truth) {
  while (FrameDue(t_s)) ++next_frame_;  // one frame even if several were due
  for (const BlockState& block : truth) {
    // Draw every random number whether or not it is used, so that one
    // block's dropout does not shift the others' noise.
    const double drop = rng_.Uniform01();
    const Eigen::Vector3d dp(rng_.Gaussian(), rng_.Gaussian(), rng_.Gaussian());
    const double dyaw = rng_.Gaussian();
    if (drop < config_.dropout_probability) continue;
    BlockSample s;
    s.name = block.name;
    s.capture_time_s = t_s;
    s.X_WB = block.X_WB;
    s.X_WB.translation() += config_.position_noise_m * dp;
    s.X_WB.linear() = RotZ(config_.yaw_noise_rad * dyaw) * block.X_WB.linear();
    pending_.push_back({t_s + config_.latency_s, s});
  }
}

std::vector<BlockSample> Camera::Deliver(double t_s) {
  std::vector<BlockSample> out;
  while (!pending_.empty() && pending_.front().deliver_at_s <= t_s + kTimeSlack) {
    out.push_back(pending_.front().sample);
    pending_.pop_front();
  }
  return out;
}

}  // namespace lynxstack::sim::internal
