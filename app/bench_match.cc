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
#include "lynxstack/match/match_series.h"
#include "lynxstack/trials/trial_summary.h"
#include "match_json.h"
#include "script_flags.h"

namespace lynxstack::app {
namespace {

// The spread of a quantity over matches: the trials' own (trial_summary.h).
using Stat = trials::MeanStd;
using trials::Describe;

nlohmann::ordered_json ToJson(const Stat& s) {
  return {{"mean", s.mean}, {"std", s.std}, {"min", s.min}, {"median", s.median}, {"max", s.max}};
}

template <typename F>
Stat Over(const std::vector<match::MatchSummary>& m, F f) {
  std::vector<double> v;
  for (const auto& x : m) v.push_back(double(f(x)));
  return Describe(v);
}

template <typename F>
int Count(const std::vector<match::MatchSummary>& m, F f) {
  int n = 0;
  for (const auto& x : m) n += f(x) ? 1 : 0;
  return n;
}

template <typename F>
int Sum(const std::vector<match::MatchSummary>& m, F f) {
  int n = 0;
  for (const auto& x : m) n += f(x);
  return n;
}

// A failure's reason without its numbers ("the prediction moved 12.3 mm"
// and "... 8.1 mm" are one kind), prefixed by the skill.
std::string FailureKind(const control::SkillRecord& r) {
  std::string why;
  for (std::size_t i = 0; i < r.failure.size(); ++i) {
    const char c = r.failure[i];
    const bool digit = (c >= '0' && c <= '9') || (c == '.' && !why.empty() && why.back() == 'N');
    if (!digit)
      why += c;
    else if (why.empty() || why.back() != 'N')
      why += 'N';
  }
  return r.skill + ": " + why;
}

nlohmann::ordered_json TeamJson(const std::vector<match::MatchSummary>& m, bool red) {
  const auto T = [red](const match::MatchSummary& x) -> const match::TeamSummary& {
    return red ? x.red : x.blue;
  };
  nlohmann::ordered_json j;
  if (!m.empty() && T(m.front()).script) {  // a script team: how its runs ended
    std::map<std::string, int> exits;
    for (const auto& x : m) ++exits[T(x).script->exit];
    j["script"] = {{"path", T(m.front()).script->path},
                   {"exits", exits},
                   {"raised", Count(m, [&](auto& x) { return !T(x).script->error.empty(); })},
                   {"failed", Count(m, [&](auto& x) { return !T(x).script->failure.empty(); })},
                   {"malformed", Sum(m, [&](auto& x) { return T(x).script->malformed; })},
                   {"commands", ToJson(Over(m, [&](auto& x) { return T(x).script->commands; }))}};
  }
  j["score"] = ToJson(Over(m, [&](auto& x) { return T(x).score; }));
  j["blocks"] = ToJson(Over(m, [&](auto& x) { return T(x).blocks; }));
  j["static_blocks"] = ToJson(Over(m, [&](auto& x) { return T(x).static_blocks; }));
  j["dynamic_blocks"] = ToJson(Over(m, [&](auto& x) { return T(x).dynamic_blocks; }));
  j["white_up"] = ToJson(Over(m, [&](auto& x) { return T(x).white_up; }));
  // The report's stack height: the top face above the goal plate (the top
  // block's altitude + 10 mm; 0 without a block).
  j["stack_height_mm"] =
      ToJson(Over(m, [&](auto& x) { return T(x).blocks > 0 ? T(x).max_altitude_mm + 10 : 0; }));
  j["last_place_s"] = ToJson(Over(m, [&](auto& x) { return T(x).last_place_s; }));
  j["towers_standing"] = Count(m, [&](auto& x) { return T(x).tower_standing; });
  j["picks_attempted"] = Sum(m, [&](auto& x) { return T(x).stats.picks_attempted; });
  j["picks_succeeded"] = Sum(m, [&](auto& x) { return T(x).stats.picks_succeeded; });
  j["failed_picks"] = ToJson(Over(m, [&](auto& x) {
    return T(x).stats.picks_attempted - T(x).stats.picks_succeeded +
           T(x).stats.interceptions_attempted - T(x).stats.interceptions_succeeded;
  }));
  j["interceptions_attempted"] =
      Sum(m, [&](auto& x) { return T(x).stats.interceptions_attempted; });
  j["interceptions_closed"] = Sum(m, [&](auto& x) { return T(x).stats.interceptions_closed; });
  j["interceptions_succeeded"] =
      Sum(m, [&](auto& x) { return T(x).stats.interceptions_succeeded; });
  j["places_attempted"] = Sum(m, [&](auto& x) { return T(x).stats.places_attempted; });
  j["places_succeeded"] = Sum(m, [&](auto& x) { return T(x).stats.places_succeeded; });
  j["drops"] = Sum(m, [&](auto& x) { return T(x).stats.drops; });
  j["towers_toppled"] = Sum(m, [&](auto& x) { return T(x).stats.towers_toppled; });
  j["towers_started"] = Sum(m, [&](auto& x) { return T(x).stats.towers_started; });
  j["goal_picks"] = Sum(m, [&](auto& x) { return T(x).stats.goal_picks; });
  j["nudges_attempted"] = Sum(m, [&](auto& x) { return T(x).stats.nudges_attempted; });
  j["nudges_succeeded"] = Sum(m, [&](auto& x) { return T(x).stats.nudges_succeeded; });
  j["collisions_backed_off"] = Sum(m, [&](auto& x) { return T(x).stats.collisions; });
  j["skill_failures"] = Sum(m, [&](auto& x) { return T(x).stats.skill_failures; });
  j["safe_holds"] = Sum(m, [&](auto& x) { return T(x).stats.safe_holds; });
  j["commands_held_non_finite"] = Sum(m, [&](auto& x) { return T(x).guard.non_finite; });
  j["commands_held_out_of_limit"] = Sum(m, [&](auto& x) { return T(x).guard.out_of_limit; });
  j["stalls_over_5s"] = Count(m, [&](auto& x) { return T(x).stats.longest_stall_s > 5.0; });
  j["idle_over_5s"] = Count(m, [&](auto& x) { return T(x).longest_idle_s > 5.0; });
  std::vector<double> plans;
  for (const auto& x : m) {
    for (double ms : T(x).stats.planner_solve_ms) plans.push_back(ms);
  }
  // Every failed skill by kind, most frequent first.
  std::map<std::string, int> kinds;
  for (const auto& x : m) {
    for (const control::SkillRecord& r : T(x).stats.skills) {
      if (!r.succeeded) ++kinds[FailureKind(r)];
    }
  }
  std::vector<std::pair<std::string, int>> sorted(kinds.begin(), kinds.end());
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](auto& a, auto& b) { return a.second > b.second; });
  nlohmann::ordered_json failures = nlohmann::ordered_json::object();
  for (const auto& [kind, n] : sorted) failures[kind] = n;
  j["failures_by_kind"] = failures;
  j["planner_solves"] = plans.size();
  j["planner_ms"] = ToJson(Describe(plans));
  // The solves by kind, pooled over the matches.
  std::map<std::string, control::SolveStatistics> kinds_pooled;
  for (const auto& x : m) {
    for (const auto& [kind, k] : T(x).stats.solves_by_kind) {
      control::SolveStatistics& p = kinds_pooled[kind];
      p.ms.insert(p.ms.end(), k.ms.begin(), k.ms.end());
      p.failures += k.failures;
    }
  }
  nlohmann::ordered_json by_kind = nlohmann::ordered_json::object();
  for (const auto& [kind, k] : kinds_pooled) by_kind[kind] = SolvesToJson(k);
  j["planner_by_kind"] = by_kind;
  // The policy's time a match (s) and its parts (match --json's
  // "controller"): the tracker's updates, the planners' solves, and the
  // rest of the policy's own Step (0 for a policy that does not time it).
  const auto total_s = [](const std::vector<double>& ms) { return 1e-3 * Total(ms); };
  j["controller_s"] = {
      {"total", ToJson(Over(m, [&](auto& x) { return T(x).controller_s; }))},
      {"estimator",
       ToJson(Over(m, [&](auto& x) { return total_s(T(x).stats.estimator_update_ms); }))},
      {"planners", ToJson(Over(m, [&](auto& x) { return total_s(T(x).stats.planner_solve_ms); }))},
      {"decisions", ToJson(Over(m, [&](auto& x) {
         const auto& st = T(x).stats;
         return st.step_ms.empty() ? 0.0
                                   : total_s(st.step_ms) - total_s(st.estimator_update_ms) -
                                         total_s(st.planner_solve_ms);
       }))}};
  return j;
}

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
      << j["skill_failures"] << ", stalls over 5 s " << j["stalls_over_5s"] << ", safe holds "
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
    std::string red = "optimal", blue = "seed", sensing = "camera", blocks = "all";
    std::uint64_t first = 1, last = 50;
    double duration_s = 60.0;
    bool json = false, per_match = false, vs_idle = false;
    int tracker_solve_every = match::PolicyOptions{}.tracker_solve_every;
    ScriptFlags script;
    match::MatchOptions options;
  };
  auto f = std::make_shared<Flags>();
  cmd->add_option("--red", f->red,
                  "red's policy: optimal, seed, none, sweeper, rammer or script:PATH (its log is "
                  "the last match's)")
      ->capture_default_str();
  cmd->add_option("--blue", f->blue, "blue's policy, as --red")->capture_default_str();
  AddScriptFlags(cmd, &f->script, "lockstep");
  cmd->add_option("--first", f->first, "first seed")->capture_default_str();
  cmd->add_option("--last", f->last, "last seed (inclusive)")->capture_default_str();
  cmd->add_option("--duration", f->duration_s, "match length (s)")
      ->check(CLI::Range(0.02, 3600.0))
      ->capture_default_str();
  cmd->add_option("--sensing", f->sensing, "exact or camera")
      ->check(CLI::IsMember({"exact", "camera"}))
      ->capture_default_str();
  cmd->add_option("--blocks", f->blocks, "which blocks red may take: all, static, dynamic")
      ->check(CLI::IsMember({"all", "static", "dynamic"}))
      ->capture_default_str();
  cmd->add_flag("--json", f->json, "print JSON");
  cmd->add_flag("--per-match", f->per_match, "also list every match");
  cmd->add_option(
         "--tracker-solve-every", f->tracker_solve_every,
         "the optimal policies' turntable trackers re-solve on every N-th update (1: each)")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  cmd->add_flag("--vs-idle", f->vs_idle,
                "also play each seed with both arms idle (the none policy) right after it, and "
                "report each match's wall time over its idle one (what the controllers cost "
                "beside the physics)");
  cmd->callback([&action, f] {
    if (f->last < f->first) throw BadInput("bench match: --last must not be before --first");
    match::MatchOptions& options = f->options;
    options.clock = ClockOf(f->script);
    ParseTeamPolicy("bench match: --red", f->red, Team::kRed, ScriptLogBase("", f->red), f->script,
                    &options.red, &options.red_options);
    ParseTeamPolicy("bench match: --blue", f->blue, Team::kBlue, ScriptLogBase("", f->blue),
                    f->script, &options.blue, &options.blue_options);
    action = [f] {
      match::MatchOptions o = f->options;
      control::ParseBlockSet(f->blocks, &o.red_options.blocks);
      o.red_options.tracker_solve_every = o.blue_options.tracker_solve_every =
          f->tracker_solve_every;
      o.duration_s = f->duration_s;
      o.sensing =
          f->sensing == "exact" ? sim::SensingConfig::Exact() : sim::SensingConfig::Camera();
      const std::vector<match::MatchSummary> m =
          match::PlayMatches(o, f->first, f->last, f->vs_idle);
      const auto ratio = [](const match::MatchSummary& x) {
        return x.wall_time_s / *x.idle_wall_time_s;
      };
      nlohmann::ordered_json j;
      j["red"] = f->red;
      j["blue"] = f->blue;
      j["seeds"] = {f->first, f->last};
      j["matches"] = m.size();
      j["duration_s"] = f->duration_s;
      j["sensing"] = f->sensing;
      j["blocks"] = f->blocks;
      j["tracker_solve_every"] = f->tracker_solve_every;
      j["red_wins"] = Count(m, [](auto& x) { return x.winner == Winner::kRed; });
      j["blue_wins"] = Count(m, [](auto& x) { return x.winner == Winner::kBlue; });
      j["ties"] = Count(m, [](auto& x) { return x.winner == Winner::kTie; });
      j["arm_contacts"] = Sum(m, [](auto& x) { return x.arm_contacts; });
      j["blocks_out_of_play"] = Sum(m, [](auto& x) { return x.out_of_play; });
      j["wall_time_s"] = ToJson(Over(m, [](auto& x) { return x.wall_time_s; }));
      if (f->vs_idle) {
        j["idle_wall_time_s"] = ToJson(Over(m, [](auto& x) { return *x.idle_wall_time_s; }));
        j["wall_time_over_idle"] = ToJson(Over(m, ratio));
      }
      j["red_team"] = TeamJson(m, true);
      j["blue_team"] = TeamJson(m, false);
      if (f->per_match) {
        nlohmann::ordered_json rows = nlohmann::ordered_json::array();
        for (const auto& x : m) {
          rows.push_back({{"seed", x.seed},
                          {"red_score", x.red.score},
                          {"blue_score", x.blue.score},
                          {"red_blocks", x.red.blocks},
                          {"blue_blocks", x.blue.blocks},
                          {"red_tower_standing", x.red.tower_standing},
                          {"blue_tower_standing", x.blue.tower_standing},
                          {"winner", ToString(x.winner)},
                          {"wall_time_s", x.wall_time_s}});
          if (f->vs_idle) {
            rows.back()["idle_wall_time_s"] = *x.idle_wall_time_s;
            rows.back()["wall_time_over_idle"] = ratio(x);
          }
        }
        j["per_match"] = rows;
      }
      if (f->json) {
        std::cout << j.dump(2) << "\n";
        return kExitOk;
      }
      std::cout << m.size() << " matches, seeds " << f->first << "-" << f->last << ", red "
                << f->red << " against blue " << f->blue << ", " << f->duration_s << " s, sensing "
                << f->sensing << ", red's blocks: " << f->blocks << "\n"
                << "  wins: red " << j["red_wins"] << ", blue " << j["blue_wins"] << ", ties "
                << j["ties"] << "; arm contacts " << j["arm_contacts"] << ", blocks out of play "
                << j["blocks_out_of_play"] << "; wall time a match "
                << j["wall_time_s"]["median"].get<double>() << " s median, "
                << j["wall_time_s"]["max"].get<double>() << " s max\n";
      if (f->vs_idle) {
        std::printf(
            "  wall time over the same seed with both arms idle: median %.2f, max %.2f "
            "(idle %.2f s median)\n",
            j["wall_time_over_idle"]["median"].get<double>(),
            j["wall_time_over_idle"]["max"].get<double>(),
            j["idle_wall_time_s"]["median"].get<double>());
      }
      PrintTeam("red", j["red_team"], std::cout);
      if (f->blue != "none") PrintTeam("blue", j["blue_team"], std::cout);
      if (f->per_match) {
        for (const auto& x : m) {
          std::printf("  seed %3llu: red %3d (%d blocks%s) blue %3d (%d blocks%s) %s, %.2f s\n",
                      static_cast<unsigned long long>(x.seed), x.red.score, x.red.blocks,
                      x.red.tower_standing ? "" : ", fell", x.blue.score, x.blue.blocks,
                      x.blue.tower_standing ? "" : ", fell", ToString(x.winner), x.wall_time_s);
          if (f->vs_idle)
            std::printf("           idle %.2f s: x %.2f\n", *x.idle_wall_time_s, ratio(x));
        }
      }
      return kExitOk;
    };
  });
}

}  // namespace lynxstack::app
