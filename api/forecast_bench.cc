#include "lynxstack/api/forecast_bench.h"

#include <algorithm>

#include "lynxstack/api/bad_request.h"
#include "lynxstack/api/json.h"
#include "lynxstack/api/match_request.h"
#include "lynxstack/match/other_arm_record.h"

namespace lynxstack::api {
namespace {

nlohmann::ordered_json Spread(const std::vector<double>& v) {
  if (v.empty()) return nullptr;
  return {{"median", Quantile(v, 0.5)},
          {"p90", Quantile(v, 0.9)},
          {"max", *std::max_element(v.begin(), v.end())}};
}

}  // namespace

nlohmann::ordered_json BenchForecast(const ForecastBenchRequest& request) {
  if (request.first > request.last)
    throw BadRequest("bench forecast: --first must not be after --last");
  if (request.opponents.empty()) throw BadRequest("bench forecast: --opponents is empty");
  nlohmann::ordered_json out = {{"red", request.red},
                                {"first", request.first},
                                {"last", request.last},
                                {"sensing", request.sensing},
                                {"opponents", nlohmann::ordered_json::array()}};
  const LynxModel model = LynxModel::Al5d();
  for (const std::string& opponent : request.opponents) {
    BenchMatchRequest m;
    m.red = request.red;
    m.blue = opponent;
    m.duration_s = request.duration_s;
    m.sensing = request.sensing;
    m.script = request.script;
    match::MatchOptions options = BenchMatchOptions(m);
    std::vector<control::HorizonErrors> all;
    std::vector<double> periods;
    for (std::uint64_t seed = request.first; seed <= request.last; ++seed) {
      options.seed = seed;
      const std::vector<control::ForecastTick> ticks = match::RecordOtherArm(options, Team::kRed);
      const std::vector<control::HorizonErrors> e =
          control::EvaluateForecast(model, Team::kRed, ticks);
      if (all.empty()) {
        all = e;
      } else {
        for (std::size_t k = 0; k < e.size(); ++k) {
          auto append = [](std::vector<double>& a, const std::vector<double>& b) {
            a.insert(a.end(), b.begin(), b.end());
          };
          append(all[k].forecast_m, e[k].forecast_m);
          append(all[k].still_m, e[k].still_m);
          append(all[k].constant_velocity_m, e[k].constant_velocity_m);
          all[k].covered += e[k].covered;
        }
      }
      control::ArmForecast f(model, Team::kRed);
      for (const auto& t : ticks) f.Update(t.t_s, t.other, t.goals_B, t.own_gripper_B);
      periods.push_back(f.period_s());
    }
    nlohmann::ordered_json o = {{"opponent", opponent}, {"period_s", periods}};
    o["horizons"] = nlohmann::ordered_json::array();
    for (const control::HorizonErrors& h : all) {
      o["horizons"].push_back(
          {{"horizon_s", h.horizon_s},
           {"predictions", h.forecast_m.size()},
           {"forecast_m", Spread(h.forecast_m)},
           {"still_m", Spread(h.still_m)},
           {"constant_velocity_m", Spread(h.constant_velocity_m)},
           {"covered",
            h.forecast_m.empty() ? 0.0 : double(h.covered) / double(h.forecast_m.size())}});
    }
    out["opponents"].push_back(o);
  }
  return out;
}

}  // namespace lynxstack::api
