#pragma once

// How well ArmForecast predicts a recorded history of the other arm: at
// every prediction time after a warm-up, the most likely hypothesis's link
// points (elbow, wrist centre, gripper) at each horizon against where they
// were then, the largest of the three errors; beside it, what holding
// still and running on at constant joint velocity predict, and how often
// the occupancy's capsules at that horizon held the observed elbow, wrist
// centre and palm centre (the gripper centre lies between the pads, in no
// capsule).

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "lynxstack/control/belief/arm_forecast.h"

namespace lynxstack::control {

// One control tick as the own team saw it: the other arm's state, the
// goals it may head for and the own gripper's centre (own base frame).
struct ForecastTick {
  double t_s = 0.0;
  ArmState other;
  std::vector<Eigen::Vector3d> goals_B;
  std::optional<Eigen::Vector3d> own_gripper_B;
};

struct HorizonErrors {
  double horizon_s = 0.0;
  std::vector<double> forecast_m;           // one per prediction time
  std::vector<double> still_m;              // q held
  std::vector<double> constant_velocity_m;  // q + tau qd, within the limits
  int covered = 0;  // the occupancy held the elbow, the wrist centre and the palm centre
};

// Horizons 0.5, 1 and 2 s (ArmForecast::kScoredHorizonsS); predictions
// every options.prediction_interval_s from warmup_s on, while the history
// reaches a horizon ahead.
std::vector<HorizonErrors> EvaluateForecast(const LynxModel& model, Team own,
                                            const std::vector<ForecastTick>& ticks,
                                            const ArmForecastOptions& options = {},
                                            double warmup_s = 1.0);

}  // namespace lynxstack::control
