#include "lynxstack/control/belief/forecast_evaluation.h"

#include <algorithm>
#include <cmath>

namespace lynxstack::control {
namespace {

double LargestError(const std::array<Eigen::Vector3d, 3>& a,
                    const std::array<Eigen::Vector3d, 3>& b) {
  double e = 0.0;
  for (std::size_t j = 0; j < 3; ++j) e = std::max(e, (a[j] - b[j]).norm());
  return e;
}

}  // namespace

std::vector<HorizonErrors> EvaluateForecast(const LynxModel& model, Team own,
                                            const std::vector<ForecastTick>& ticks,
                                            const ArmForecastOptions& options, double warmup_s) {
  std::vector<HorizonErrors> out;
  for (const double tau : ArmForecast::kScoredHorizonsS) out.push_back({tau, {}, {}, {}, 0});
  ArmForecast forecast(model, own, options);
  double last_s = -1e9;
  for (std::size_t i = 0; i < ticks.size(); ++i) {
    const ForecastTick& tick = ticks[i];
    forecast.Update(tick.t_s, tick.other, tick.goals_B, tick.own_gripper_B);
    if (tick.t_s < warmup_s || tick.t_s - last_s < options.prediction_interval_s - 1e-9) continue;
    last_s = tick.t_s;
    const ocp::ArmOccupancy occupancy = forecast.Occupancy();
    const JointVector lo = model.lower_limits(), hi = model.upper_limits();
    for (HorizonErrors& h : out) {
      // The tick a horizon ahead (ticks are a control period apart).
      const std::size_t j = i + std::size_t(std::lround(h.horizon_s / kControlPeriodS));
      if (j >= ticks.size()) continue;
      const auto actual = forecast.ScoredPoints(ticks[j].other.q);
      const double tau = ticks[j].t_s - tick.t_s;
      h.forecast_m.push_back(LargestError(
          forecast.ScoredPoints(forecast.Predict(forecast.most_likely(), tau)), actual));
      h.still_m.push_back(LargestError(forecast.ScoredPoints(tick.other.q), actual));
      h.constant_velocity_m.push_back(LargestError(
          forecast.ScoredPoints((tick.other.q + tau * tick.other.qd).cwiseMax(lo).cwiseMin(hi)),
          actual));
      // Covered: the elbow, the wrist centre and the palm's centre, where
      // they were then, each inside a capsule of the occupancy then.
      const auto links = forecast.Links(ticks[j].other.q, ticks[j].other.gripper_mm);
      bool all_in = true;
      for (const Eigen::Vector3d& p : {links[1].a, links[2].a, links[2].b}) {
        bool in = false;
        for (int c = 0; c < occupancy.capsule_count() && !in; ++c)
          in = ocp::CapsuleDistance(occupancy.At(c, ticks[j].t_s), {}, p) <= 0.0;
        all_in = all_in && in;
      }
      h.covered += all_in;
    }
  }
  return out;
}

}  // namespace lynxstack::control
