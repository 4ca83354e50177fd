#include "sample_stats.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "lynxstack/estimators/turntable_model.h"

namespace lynxstack::estimators::internal {

double Median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const std::size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + long(mid), v.end());
  return v[mid];
}

double CircularMean(const std::vector<double>& angles_rad, double k) {
  double s = 0.0, c = 0.0;
  for (const double a : angles_rad) {
    s += std::sin(k * a);
    c += std::cos(k * a);
  }
  return std::atan2(s, c) / k;
}

double Slope(const std::vector<double>& t, const std::vector<double>& y) {
  const double tm = std::accumulate(t.begin(), t.end(), 0.0) / double(t.size());
  const double ym = std::accumulate(y.begin(), y.end(), 0.0) / double(y.size());
  double num = 0.0, den = 0.0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    num += (t[k] - tm) * (y[k] - ym);
    den += (t[k] - tm) * (t[k] - tm);
  }
  return den > 0 ? num / den : 0.0;
}

std::vector<double> UnwrapQuarterTurns(const std::vector<double>& yaw_rad) {
  std::vector<double> u(yaw_rad.size());
  for (std::size_t k = 0; k < yaw_rad.size(); ++k) {
    u[k] = k == 0 ? yaw_rad[0] : u[k - 1] + WrapQuarterTurn(yaw_rad[k] - yaw_rad[k - 1]);
  }
  return u;
}

}  // namespace lynxstack::estimators::internal
