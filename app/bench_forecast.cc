// lynxstack bench forecast: the other arm's forecast scored on every
// opponent (api/forecast_bench.h), as a table or JSON.

#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <memory>

#include "command.h"
#include "lynxstack/api/forecast_bench.h"
#include "lynxstack/api/match_request.h"
#include "script_flags.h"

namespace lynxstack::app {

void RegisterBenchForecastCommand(CLI::App& bench, Action& action) {
  CLI::App* cmd = bench.add_subcommand(
      "forecast",
      "The other arm's forecast (still, braking, periodic, heading for a goal; weighted online) "
      "scored on recorded matches against each opponent: its error at 0.5, 1 and 2 s beside "
      "holding still and constant joint velocity, and how often its occupancy held the arm");
  struct Flags {
    api::ForecastBenchRequest request;
    bool json = false;
  };
  auto f = std::make_shared<Flags>();
  cmd->add_option("--opponents", f->request.opponents,
                  "blue's policies, each scored in turn (as bench match's --blue)")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--red", f->request.red, "red's policy, whose view is recorded")
      ->capture_default_str();
  AddScriptFlags(cmd, &f->request.script, "lockstep");
  cmd->add_option("--first", f->request.first, "first seed")->capture_default_str();
  cmd->add_option("--last", f->request.last, "last seed (inclusive)")->capture_default_str();
  cmd->add_option("--duration", f->request.duration_s, "match length (s)")
      ->check(CLI::Range(0.02, 3600.0))
      ->capture_default_str();
  cmd->add_option("--sensing", f->request.sensing, "exact or camera")
      ->check(CLI::IsMember({"exact", "camera"}))
      ->capture_default_str();
  cmd->add_flag("--json", f->json, "print JSON");
  cmd->callback([&action, f] {
    action = [f] {
      const nlohmann::ordered_json j = api::BenchForecast(f->request);
      if (f->json) {
        std::cout << j.dump(2) << "\n";
        return kExitOk;
      }
      std::printf("forecast of blue's arm as red (%s) saw it, seeds %llu-%llu, sensing %s\n",
                  f->request.red.c_str(), (unsigned long long)f->request.first,
                  (unsigned long long)f->request.last, f->request.sensing.c_str());
      std::printf("%-10s %4s %6s  %-20s %-20s %-20s %7s\n", "opponent", "tau", "n",
                  "forecast mm med/p90", "still mm med/p90", "const vel med/p90", "covered");
      for (const auto& o : j["opponents"]) {
        for (const auto& h : o["horizons"]) {
          if (h["forecast_m"].is_null()) continue;
          const auto mm = [&h](const char* k, const char* q) {
            return 1e3 * h[k][q].get<double>();
          };
          std::printf("%-10s %4.1f %6d  %8.0f / %-9.0f %8.0f / %-9.0f %8.0f / %-9.0f %6.0f%%\n",
                      o["opponent"].get<std::string>().c_str(), h["horizon_s"].get<double>(),
                      h["predictions"].get<int>(), mm("forecast_m", "median"),
                      mm("forecast_m", "p90"), mm("still_m", "median"), mm("still_m", "p90"),
                      mm("constant_velocity_m", "median"), mm("constant_velocity_m", "p90"),
                      100.0 * h["covered"].get<double>());
        }
      }
      return kExitOk;
    };
  });
}

}  // namespace lynxstack::app
