#include "on_table.h"

#include <algorithm>
#include <cmath>

#include "sample_stats.h"

namespace lynxstack::estimators::internal {

bool IsOnTable(const std::vector<double>& t_s, const std::vector<Eigen::Vector3d>& p_W,
               const std::vector<double>& yaw_rad, const TurntableFitOptions& options) {
  std::vector<double> xs, ys;
  for (const Eigen::Vector3d& p : p_W) {
    xs.push_back(p.x());
    ys.push_back(p.y());
  }
  const Eigen::Vector2d median(Median(xs), Median(ys));
  std::vector<double> distance;
  for (const Eigen::Vector3d& p : p_W) distance.push_back((p.head<2>() - median).norm());
  std::sort(distance.begin(), distance.end());
  const double q90 = distance[std::size_t(0.9 * double(distance.size() - 1))];
  const double turn =
      std::abs(Slope(t_s, UnwrapQuarterTurns(yaw_rad))) * (t_s.back() - t_s.front());
  const double min_travel_m = std::max(options.min_motion_m, 6.0 * options.position_sigma_m);
  return 2.0 * q90 > min_travel_m || (options.use_yaw && turn > options.min_motion_yaw_rad);
}

}  // namespace lynxstack::estimators::internal
