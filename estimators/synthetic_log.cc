#include "lynxstack/estimators/synthetic_log.h"

#include <algorithm>
#include <cmath>

#include "lynxstack/core/geometry.h"
#include "lynxstack/core/random_stream.h"

namespace lynxstack::estimators {

SyntheticLog MakeSyntheticLog(const SyntheticLogSpec& spec, std::uint64_t seed) {
  RandomStream rng(seed);
  SyntheticLog log;
  const TurntableEstimate& truth = spec.truth;
  const int frames = int(std::floor(spec.duration_s * spec.rate_hz)) + 1;
  for (int f = 0; f < frames; ++f) {
    const double t = spec.t_start_s + double(f) / spec.rate_hz;
    for (std::size_t i = 0; i < truth.tracks.size(); ++i) {
      const BlockTrack& track = truth.tracks[i];
      Eigen::Vector3d p = truth.Position(track, t);
      double yaw = truth.Yaw(track, t);
      if (spec.removed_track && *spec.removed_track == i && t >= spec.removal_time_s) {
        // Dragged at half the rate, then lifted from where the drag ended.
        const double t_lift = spec.removal_time_s + 0.5 * spec.removal_drag_s;
        const double t_track = spec.removal_time_s + 0.5 * (t - spec.removal_time_s);
        const double dt = std::max(0.0, t - spec.removal_time_s - spec.removal_drag_s);
        const Eigen::Vector3d at = truth.Position(track, std::min(t_track, t_lift));
        const Eigen::Vector2d out = (at.head<2>() - truth.center_m).normalized();
        p = at + Eigen::Vector3d(0.1 * dt * out.x(), 0.1 * dt * out.y(), 0.2 * dt);
        yaw = truth.Yaw(track, std::min(t_track, t_lift));
      }
      // Every draw happens whether used or not, so streams stay aligned.
      const double u = rng.Uniform01();
      const double direction = rng.Uniform(0.0, 2 * M_PI);
      const Eigen::Vector3d noise(rng.Gaussian(), rng.Gaussian(), rng.Gaussian());
      const double yaw_noise = rng.Gaussian();
      const bool outlier = u < spec.outlier_fraction;
      if (outlier) {
        p +=
            spec.outlier_magnitude_m * Eigen::Vector3d(std::cos(direction), std::sin(direction), 0);
      }
      p += spec.position_sigma_m * noise;
      yaw += spec.yaw_sigma_rad * yaw_noise;
      log.samples.push_back({track.name, t, MakePose(RotZ(yaw), p)});
      log.is_outlier.push_back(outlier);
    }
  }
  return log;
}

}  // namespace lynxstack::estimators
