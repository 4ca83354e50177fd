// lynxstack bench match: many seeded matches with one setting, aggregated
// (docs/RESULTS.md's tables come from it).

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "command.h"
#include "lynxstack/api/bench_match_json.h"
#include "lynxstack/match/match_series.h"
#include "script_flags.h"

namespace lynxstack::app {
namespace {

void PrintTeam(const char* label, const nlohmann::ordered_json& j, std::ostream& out) {
  const auto ms = [](const nlohmann::ordered_json& s) {
    char b[96];
    std::snprintf(b, sizeof b, "%.1f +/- %.1f (min %.0f, median %.0f, max %.0f)",
                  s["mean"].get<double>(), s["std"].get<double>(), s["min"].get<double>(),
                  s["median"].get<double>(), s["max"].get<double>());
    return std::string(b);
  };
  const auto m1 = [](const nlohmann::ordered_json& s) {
    char b[48];
    std::snprintf(b, sizeof b, "%.2f +/- %.2f", s["mean"].get<double>(), s["std"].get<double>());
    return std::string(b);
  };
  out << label << "\n"
      << "  score            " << ms(j["score"]) << "\n"
      << "  blocks stacked   " << m1(j["blocks"]) << " (static " << m1(j["static_blocks"])
      << ", dynamic " << m1(j["dynamic_blocks"]) << "), white faces up " << m1(j["white_up"])
      << "\n"
      << "  stack height mm  " << m1(j["stack_height_mm"]) << ", towers standing "
      << j["towers_standing"] << "\n"
      << "  last place at s  " << m1(j["last_place_s"]) << "\n"
      << "  picks " << j["picks_succeeded"] << "/" << j["picks_attempted"] << ", interceptions "
      << j["interceptions_succeeded"] << "/" << j["interceptions_attempted"]
      << " (fingers closed on " << j["interceptions_closed"] << "), places "
      << j["places_succeeded"] << "/" << j["places_attempted"] << ", failed picks a match "
      << m1(j["failed_picks"]) << "\n"
      << "  drops " << j["drops"] << ", towers toppled (as sensed) " << j["towers_toppled"]
      << ", towers begun beside the first " << j["towers_started"] << ", picks from the goal "
      << j["goal_picks"] << ", nudges " << j["nudges_succeeded"] << "/" << j["nudges_attempted"]
      << ", collisions backed off " << j["collisions_backed_off"] << ", failed skills "
      << j["skill_failures"] << ", stalls over 5 s " << j["stalls_over_5s"]
      << ", stopped with blocks left " << j["stopped_with_blocks_left"] << ", safe holds "
      << j["safe_holds"] << ", commands held by the guard " << j["commands_held_non_finite"]
      << " non-finite, " << j["commands_held_out_of_limit"] << " out of limit\n"
      << "  planner: " << j["planner_solves"] << " solves, median "
      << j["planner_ms"]["median"].get<double>() << " ms, max "
      << j["planner_ms"]["max"].get<double>() << " ms\n";
  for (const auto& [kind, k] : j["planner_by_kind"].items()) {
    char b[160];
    std::snprintf(
        b, sizeof b, "    %s: %d solves (%d failed), median %.1f ms, p99 %.1f ms, max %.1f ms\n",
        kind.c_str(), k["solves"].get<int>(), k["failures"].get<int>(),
        k["median_ms"].get<double>(), k["p99_ms"].get<double>(), k["max_ms"].get<double>());
    out << b;
  }
  const auto median = [&](const char* part) {
    char b[32];
    std::snprintf(b, sizeof b, "%.3f", j["controller_s"][part]["median"].get<double>());
    return std::string(b);
  };
  out << "  controller s a match (medians): " << median("total") << " (estimator "
      << median("estimator") << ", planners " << median("planners") << ", decisions "
      << median("decisions") << ")\n";
  if (j.contains("script")) {
    const nlohmann::ordered_json& s = j["script"];
    out << "  script " << s["path"].get<std::string>() << ": ends";
    for (const auto& [exit, n] : s["exits"].items()) out << " " << exit << " x" << n;
    out << "; raised in " << s["raised"] << ", failed in " << s["failed"] << " matches, "
        << s["malformed"] << " malformed requests, commands a match " << m1(s["commands"]) << "\n";
  }
  for (const auto& [kind, n] : j["failures_by_kind"].items()) {
    out << "  failed " << n.get<int>() << "x  " << kind << "\n";
  }
}

}  // namespace

void RegisterBenchMatchCommand(CLI::App& bench, Action& action) {
  CLI::App* cmd = bench.add_subcommand(
      "match",
      "Many seeded matches with one setting, aggregated: scores and their spread, "
      "blocks, white faces, towers standing, every failure mode counted");
  struct Flags {
    api::BenchMatchRequest request;
    bool json = false;
  };
  auto f = std::make_shared<Flags>();
  cmd->add_option("--red", f->request.red,
                  "red's policy: optimal, seed, none, sweeper, rammer, parker, "
                  "swinger, hoverer or "
                  "script:PATH (its log is "
                  "the last match's)")
      ->capture_default_str();
  cmd->add_option("--blue", f->request.blue, "blue's policy, as --red")->capture_default_str();
  AddScriptFlags(cmd, &f->request.script, "lockstep");
  cmd->add_option("--first", f->request.first, "first seed")->capture_default_str();
  cmd->add_option("--last", f->request.last, "last seed (inclusive)")->capture_default_str();
  cmd->add_option("--duration", f->request.duration_s, "match length (s)")
      ->check(CLI::Range(0.02, 3600.0))
      ->capture_default_str();
  cmd->add_option("--sensing", f->request.sensing, "exact or camera")
      ->check(CLI::IsMember({"exact", "camera"}))
      ->capture_default_str();
  cmd->add_option("--blocks", f->request.blocks, "which blocks red may take: all, static, dynamic")
      ->check(CLI::IsMember({"all", "static", "dynamic"}))
      ->capture_default_str();
  cmd->add_flag("--json", f->json, "print JSON");
  cmd->add_flag("--per-match", f->request.per_match, "also list every match");
  cmd->add_option(
         "--tracker-solve-every", f->request.tracker_solve_every,
         "the optimal policies' turntable trackers re-solve on every N-th update (1: each)")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  cmd->add_flag("--vs-idle", f->request.vs_idle,
                "also play each seed with both arms idle (the none policy) right after it, and "
                "report each match's wall time over its idle one (what the controllers cost "
                "beside the physics)");
  cmd->callback([&action, f] {
    const match::MatchOptions options = api::BenchMatchOptions(f->request);
    action = [f, options] {
      const std::vector<match::MatchSummary> m =
          match::PlayMatches(options, f->request.first, f->request.last, f->request.vs_idle);
      nlohmann::ordered_json j = api::BenchMatchToJson(m, f->request);
      if (f->json) {
        std::cout << j.dump(2) << "\n";
        return kExitOk;
      }
      std::cout << m.size() << " matches, seeds " << f->request.first << "-" << f->request.last
                << ", red " << f->request.red << " against blue " << f->request.blue << ", "
                << f->request.duration_s << " s, sensing " << f->request.sensing
                << ", red's blocks: " << f->request.blocks << "\n"
                << "  wins: red " << j["red_wins"] << ", blue " << j["blue_wins"] << ", ties "
                << j["ties"] << "; arm contacts " << j["arm_contacts"] << ", blocks out of play "
                << j["blocks_out_of_play"] << "; wall time a match "
                << j["wall_time_s"]["median"].get<double>() << " s median, "
                << j["wall_time_s"]["max"].get<double>() << " s max\n";
      if (f->request.vs_idle) {
        std::printf(
            "  wall time over the same seed with both arms idle: median %.2f, max %.2f "
            "(idle %.2f s median)\n",
            j["wall_time_over_idle"]["median"].get<double>(),
            j["wall_time_over_idle"]["max"].get<double>(),
            j["idle_wall_time_s"]["median"].get<double>());
      }
      PrintTeam("red", j["red_team"], std::cout);
      if (f->request.blue != "none") PrintTeam("blue", j["blue_team"], std::cout);
      if (f->request.per_match) {
        for (const auto& x : j["per_match"]) {
          std::printf("  seed %3llu: red %3d (%d blocks%s) blue %3d (%d blocks%s) %s, %.2f s\n",
                      x["seed"].get<unsigned long long>(), x["red_score"].get<int>(),
                      x["red_blocks"].get<int>(),
                      x["red_tower_standing"].get<bool>() ? "" : ", fell",
                      x["blue_score"].get<int>(), x["blue_blocks"].get<int>(),
                      x["blue_tower_standing"].get<bool>() ? "" : ", fell",
                      x["winner"].get<std::string>().c_str(), x["wall_time_s"].get<double>());
          if (f->request.vs_idle) {
            std::printf("           idle %.2f s: x %.2f\n", x["idle_wall_time_s"].get<double>(),
                        x["wall_time_over_idle"].get<double>());
          }
        }
      }
      return kExitOk;
    };
  });
}

}  // namespace lynxstack::app
