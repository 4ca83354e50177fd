// ArmForecast's period (the kPeriodic hypothesis): the lag at which the
// other arm's recent joint history best repeats itself.

#include <algorithm>
#include <cmath>
#include <vector>

#include "lynxstack/control/belief/arm_forecast.h"

namespace lynxstack::control {

void ArmForecast::FitPeriod() {
  // The history resampled at the tick, oldest first; then over its last
  // window of n samples, the normalised difference between it and itself
  // a lag of L ticks earlier, at every lag in the search range.
  period_s_ = 0.0;
  const double t_now = history_.back().t_s, dt = kControlPeriodS;
  const int total = int(std::floor((t_now - history_.front().t_s) / dt)) + 1;
  const int n = int(std::round(options_.period_window_s / dt));
  const int min_lag = int(std::round(options_.min_period_s / dt));
  const int max_lag = std::min(int(std::round(options_.max_period_s / dt)), total - n);
  if (max_lag < min_lag + 2) return;
  std::vector<JointVector> q(static_cast<std::size_t>(total));
  const auto resample = [&](int i) { q[std::size_t(i)] = History(t_now - (total - 1 - i) * dt); };
  const int w0 = total - n;  // the window's first sample
  // The window first: an arm that has not moved there has no period.
  for (int i = w0; i < total; ++i) resample(i);
  JointVector mean = JointVector::Zero(), var = JointVector::Zero();
  for (int i = w0; i < total; ++i) mean += q[std::size_t(i)];
  mean /= n;
  for (int i = w0; i < total; ++i) var += (q[std::size_t(i)] - mean).cwiseAbs2();
  var /= n;
  if (var.cwiseSqrt().sum() < options_.min_period_motion_rad) return;
  for (int i = 0; i < w0; ++i) resample(i);
  std::vector<double> residuals;
  for (int L = min_lag; L <= max_lag; ++L) {
    double c = 0.0;
    for (int i = w0; i < total; ++i) c += (q[std::size_t(i)] - q[std::size_t(i - L)]).squaredNorm();
    residuals.push_back(c / n / (2.0 * var.sum()));
  }
  // The shortest lag at a local minimum within 20 % (and 0.01) of the
  // least: a period's multiples fit as well.
  const double least = *std::min_element(residuals.begin(), residuals.end());
  if (least > options_.max_period_residual) return;
  for (std::size_t k = 1; k + 1 < residuals.size(); ++k) {
    const double a = residuals[k - 1], b = residuals[k], c = residuals[k + 1];
    if (b > a || b > c || b > least * 1.2 + 0.01) continue;
    // A parabola through the minimum and its neighbours.
    const double den = a - 2 * b + c;
    const double shift = den > 1e-12 ? 0.5 * (a - c) / den : 0.0;
    period_s_ = (min_lag + double(k) + shift) * dt;
    return;
  }
}

}  // namespace lynxstack::control
