#pragma once

// The other arm's forecast scored on every opponent (`lynxstack bench
// forecast`): for each opponent named, seeded matches against red's
// policy, blue's arm recorded as red saw it and forecast tick by tick
// (control/belief/forecast_evaluation.h); per horizon the forecast's error
// (median, 90th percentile, largest), beside holding still and running on
// at constant joint velocity, and how often the occupancy held the arm.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "lynxstack/api/team_policy.h"

namespace lynxstack::api {

struct ForecastBenchRequest {
  std::vector<std::string> opponents = {"none",   "seed",   "optimal", "sweeper",
                                        "rammer", "parker", "swinger", "hoverer"};
  std::string red = "optimal";
  std::uint64_t first = 1, last = 5;
  double duration_s = 60.0;
  std::string sensing = "camera";
  ScriptSettings script{"lockstep"};
};

// {"red", "first", "last", "sensing", "opponents": [{"opponent", "period_s"
// (the fit at each match's end, 0 for none), "horizons": [{"horizon_s",
// "predictions", "forecast_m", "still_m", "constant_velocity_m" (each
// {median, p90, max}), "covered"}]}]}. Throws BadRequest for a bad name.
nlohmann::ordered_json BenchForecast(const ForecastBenchRequest& request);

}  // namespace lynxstack::api
