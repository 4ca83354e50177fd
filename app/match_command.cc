// lynxstack match: play one simulated match between two policies and print
// the referee's scoreboard and each team's statistics.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <numeric>
#include <string>
#include <vector>

#include "command.h"
#include "lynxstack/api/json.h"
#include "lynxstack/api/match_json.h"
#include "lynxstack/api/match_request.h"
#include "lynxstack/match/match.h"
#include "lynxstack/trials/trial_settings.h"
#include "score_report.h"
#include "script_flags.h"

namespace lynxstack::app {
namespace {

void PrintTeam(const char* label, const match::TeamResult& team, std::ostream& out) {
  const control::PolicyStatistics& s = team.stats;
  char line[512];
  std::snprintf(line, sizeof line,
                "%s (%s): picks %d/%d, interceptions %d/%d (fingers closed on %d), places %d/%d, "
                "drops %d, towers "
                "toppled %d, towers begun beside the first %d, regrasps %d, picks from the goal "
                "%d, nudges %d/%d, collisions %d, failed "
                "skills %d, safe holds %d, commands held by the guard %d\n"
                "    planner: %zu solves (%d failed), median %.1f ms, p90 %.1f ms, max %.1f ms; "
                "estimator: %d updates, median %.2f ms\n",
                label, control::ToString(team.policy), s.picks_succeeded, s.picks_attempted,
                s.interceptions_succeeded, s.interceptions_attempted, s.interceptions_closed,
                s.places_succeeded, s.places_attempted, s.drops, s.towers_toppled, s.towers_started,
                s.regrasps, s.goal_picks, s.nudges_succeeded, s.nudges_attempted, s.collisions,
                s.skill_failures, s.safe_holds, team.guard.held(), s.planner_solve_ms.size(),
                s.planner_failures, api::Quantile(s.planner_solve_ms, 0.5),
                api::Quantile(s.planner_solve_ms, 0.9), api::Quantile(s.planner_solve_ms, 1.0),
                s.estimator_updates, api::Quantile(s.estimator_update_ms, 0.5));
  out << line;
  const match::WorldStatistics& w = team.world;
  out << "    the world saw: grasps " << w.grasps << " (turntable " << w.turntable_grasps
      << "), places on its goal " << w.goal_places << ", drops " << w.drops
      << ", knocked out of play " << w.knocked_out << ", arm contacts " << w.arm_contacts;
  if (!w.scoring.empty()) {
    out << "; its scoring blocks let go at";
    for (const match::ScoringBlockTime& b : w.scoring) {
      char at[32];
      std::snprintf(at, sizeof at, b.t_s ? " %.2f" : " -", b.t_s.value_or(0.0));
      out << at;
    }
    out << " s";
  }
  out << "\n";
  if (team.script) {
    const team::ScriptReport& r = *team.script;
    out << "    script " << (r.path.empty() ? "(external)" : r.path) << ": " << r.exit << ", "
        << r.commands << " commands";
    if (r.malformed > 0) out << ", " << r.malformed << " malformed requests";
    if (!r.compat.empty()) out << ", as " << r.compat << "'s Python";
    if (r.ragged_arrays > 0) out << ", " << r.ragged_arrays << " ragged arrays made object arrays";
    if (r.log_dropped_bytes > 0) {
      out << ", " << r.log_dropped_bytes << " bytes of its output dropped at the log's cap";
    }
    if (r.ended_s) out << ", ended by itself at " << *r.ended_s << " s";
    if (!r.error.empty()) out << "; raised " << r.error;
    if (!r.failure.empty()) out << "; " << r.failure;
    out << "; log " << r.log_path << "\n";
  }
}

}  // namespace

void RegisterMatchCommand(CLI::App& app, Action& action) {
  CLI::App* cmd =
      app.add_subcommand("match",
                         "Play one simulated 60 s match between two policies; print the referee's "
                         "scoreboard and each team's statistics");
  struct Flags {
    api::MatchRequest request;
    bool json = false;
    bool verbose = false;
  };
  auto flags = std::make_shared<Flags>();
  cmd->add_option("--red", flags->request.red,
                  "red's policy: optimal, seed, none, sweeper, rammer, parker, "
                  "swinger, hoverer, "
                  "script:PATH (a team's "
                  "Python script, docs/TEAM_SCRIPTS.md) or external (a script you start by hand)")
      ->capture_default_str();
  cmd->add_option("--blue", flags->request.blue, "blue's policy, as --red")->capture_default_str();
  AddScriptFlags(cmd, &flags->request.script, "realtime");
  cmd->add_option("--seed", flags->request.seed, "world seed (blocks and sensing)")
      ->capture_default_str();
  cmd->add_option("--duration", flags->request.duration_s, "match length (s of simulated time)")
      ->check(CLI::Range(0.02, 3600.0))
      ->capture_default_str();
  cmd->add_option("--sensing", flags->request.sensing,
                  "exact: the course's exact poses at 50 Hz; camera: 30 Hz, 50 ms latency, "
                  "1 mm and 1 degree noise, 2 % dropouts")
      ->check(CLI::IsMember({"exact", "camera"}))
      ->capture_default_str();
  cmd->add_option("--replay", flags->request.replay,
                  "write a replay (JSON Lines, docs/REPLAY_FORMAT.md)");
  cmd->add_option("--fault", flags->request.fault,
                  "a fault to play through, as lynxstack trials --fault (docs/HARDENING.md): none, "
                  "dropouts, latency, noise, rate-step, knock; sweeper and rammer are blue")
      ->capture_default_str();
  cmd->add_flag("--json", flags->json, "print the result as JSON");
  cmd->add_flag("--verbose", flags->verbose,
                "also list every skill each policy ran, and copy a script's output to stderr "
                "as it comes");
  cmd->callback([&action, flags, cmd] {
    flags->request.blue_given = cmd->count("--blue") > 0;
    flags->request.echo = flags->verbose;
    // (blue as played: a fault's policy when the fault is blue's.)
    const match::MatchOptions options = api::MatchOptionsFor(flags->request, &flags->request.blue);
    action = [flags, options] {
      const match::MatchResult r = match::PlayMatch(options);
      if (flags->json) {
        std::cout << api::MatchResultToJson(
                         r, {flags->request.seed, flags->request.duration_s, options.sensing.name,
                             flags->request.fault, options.clock})
                         .dump(2)
                  << "\n";
      } else {
        char line[200];
        std::snprintf(
            line, sizeof line,
            "seed %llu: red %s against blue %s, %.0f s, sensing %s; %.2f s of wall time\n\n",
            static_cast<unsigned long long>(flags->request.seed), flags->request.red.c_str(),
            flags->request.blue.c_str(), r.sim_time_s, options.sensing.name.c_str(), r.wall_time_s);
        std::cout << line;
        PrintScoreReport(r.score, std::cout);
        std::cout << "\n";
        PrintTeam("red ", r.red, std::cout);
        PrintTeam("blue", r.blue, std::cout);
        if (flags->verbose) {
          for (const auto* team : {&r.red, &r.blue}) {
            std::cout << "\n" << (team == &r.red ? "red" : "blue") << " skills:\n";
            for (const control::SkillRecord& k : team->stats.skills) {
              // (The failure after the fixed-size line: it can be longer.)
              std::snprintf(line, sizeof line, "  %6.2f-%6.2f %-12s %-14s ", k.t_start_s, k.t_end_s,
                            k.skill.c_str(), k.target.c_str());
              std::cout << line << (k.succeeded ? "ok" : "FAILED: " + k.failure) << "\n";
            }
          }
        }
        if (!flags->request.replay.empty())
          std::cout << "\nreplay written to " << flags->request.replay << "\n";
      }
      return kExitOk;
    };
  });
}

}  // namespace lynxstack::app
