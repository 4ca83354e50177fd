// lynxstack tournament: a round robin of built-in policies and team scripts
// (api/tournament.h, docs/TOURNAMENT.md), resumable and shardable; and
// `tournament merge`, which joins shards into the tournament they came from.

#include <CLI/CLI.hpp>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>

#include "command.h"
#include "lynxstack/api/tournament.h"
#include "lynxstack/core/stop_request.h"
#include "script_flags.h"

namespace lynxstack::app {
namespace {

void PrintStandings(const api::TournamentResult& r, const std::string& out) {
  std::printf("%d of %d games; ratings: Bradley-Terry, in Elo points (+/- one std)\n",
              int(r.games.size()), r.total_games);
  std::printf("%-4s %-22s %6s %4s %4s %4s %7s %7s %7s %13s\n", "", "entrant", "played", "W", "D",
              "L", "for", "against", "margin", "rating");
  int rank = 0;
  for (const api::Standing& s : r.standings) {
    std::printf("%-4d %-22s %6d %4d %4d %4d %7ld %7ld %7.1f %6.0f +/- %3.0f\n", ++rank,
                s.entrant.c_str(), s.played, s.wins, s.draws, s.losses, s.points_for,
                s.points_against, s.mean_margin, s.rating, s.rating_std);
  }
  int failed = 0;
  for (const api::GameRow& g : r.games) failed += g.status != "ok";
  if (failed > 0) std::printf("%d games did not end (games.csv says why)\n", failed);
  std::printf("games: %s/games.csv; page: %s/index.html\n", out.c_str(), out.c_str());
}

// "A-B" or "A".
void ParseSeeds(const std::string& text, std::uint64_t* first, std::uint64_t* last) {
  unsigned long long a = 0, b = 0;
  char dash = 0, extra = 0;
  const int n = std::sscanf(text.c_str(), "%llu%c%llu%c", &a, &dash, &b, &extra);
  if (n == 1) {
    b = a;
  } else if (n != 3 || dash != '-') {
    throw BadInput("tournament: --seeds: not FIRST-LAST: '" + text + "'");
  }
  *first = a;
  *last = b;
}

extern "C" void StopOnSigint(int) { RequestStop(); }

}  // namespace

void RegisterTournamentCommand(CLI::App& app, Action& action) {
  CLI::App* cmd = app.add_subcommand(
      "tournament",
      "A round robin: every pairing of the ENTRANTs plays every seed in both colours, each game "
      "a lockstep match in a worker process; games.csv, the standings (Bradley-Terry ratings) and "
      "a page in --out DIR; run again to go on after a stop");
  struct Flags {
    api::TournamentRequest request;
    std::string seeds = "1";
    bool json = false;
  };
  auto f = std::make_shared<Flags>();
  cmd->add_option("ENTRANT", f->request.entrants,
                  "a built-in policy (optimal, seed, none, sweeper, ...), a team's folder (with "
                  "final.py), a script file or script:PATH");
  cmd->add_option("--seeds", f->seeds, "FIRST-LAST (or one seed)")->capture_default_str();
  cmd->add_option("--out", f->request.out, "the tournament's directory");
  cmd->add_option("--jobs", f->request.jobs, "worker processes at once (default: one per core)");
  cmd->add_option("--sensing", f->request.sensing, "camera or exact")->capture_default_str();
  cmd->add_option("--duration", f->request.duration_s, "each game's length, s of match time")
      ->capture_default_str();
  cmd->add_flag("--replays", f->request.replays,
                "each game's replay and replay page, in DIR/replays, linked from the page");
  cmd->add_option("--shard", f->request.shard, "play only the games g with g % N == K - 1: K/N");
  cmd->add_option("--time-limit", f->request.time_limit_s,
                  "wall-clock seconds a game may take before its worker is killed")
      ->capture_default_str();
  cmd->add_flag("--json", f->json, "print the standings as JSON");
  AddScriptFlags(cmd, &f->request.script, "lockstep");

  CLI::App* merge = cmd->add_subcommand(
      "merge", "Join the shards' directories into one tournament, as an unsharded run");
  auto dirs = std::make_shared<std::vector<std::string>>();
  auto merge_out = std::make_shared<std::string>();
  auto merge_json = std::make_shared<bool>(false);
  merge->add_option("DIR", *dirs, "the shards' --out directories")->required();
  merge->add_option("--out", *merge_out, "directory for the merged tournament")->required();
  merge->add_flag("--json", *merge_json, "print the standings as JSON");
  merge->callback([&action, dirs, merge_out, merge_json] {
    action = [dirs, merge_out, merge_json] {
      const api::TournamentResult r = api::MergeTournaments(*dirs, *merge_out);
      if (*merge_json) {
        std::cout << r.json.dump(2) << "\n";
      } else {
        PrintStandings(r, *merge_out);
      }
      return kExitOk;
    };
  });
  cmd->callback([&action, f, cmd] {
    if (cmd->got_subcommand("merge")) return;
    ParseSeeds(f->seeds, &f->request.first_seed, &f->request.last_seed);
    const api::TournamentPlan plan = api::CheckTournamentRequest(f->request);
    action = [f, plan] {
      // Ctrl-C: the workers are killed and reaped, the games played so far
      // kept; the same command goes on from there.
      std::signal(SIGINT, StopOnSigint);
      try {
        const api::TournamentResult r = api::RunTournament(f->request, plan, stderr);
        if (f->json) {
          std::cout << r.json.dump(2) << "\n";
        } else {
          PrintStandings(r, f->request.out);
        }
      } catch (const Stopped&) {
        std::fprintf(stderr,
                     "tournament: stopped (Ctrl-C); the games played are in %s/games.csv: run "
                     "the same command to go on\n",
                     f->request.out.c_str());
        return 130;
      }
      return kExitOk;
    };
  });
}

}  // namespace lynxstack::app
