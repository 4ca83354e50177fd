#pragma once

// A round-robin tournament, as `lynxstack tournament` and
// lynxstack.tournament() play it (docs/TOURNAMENT.md): every pairing of the
// entrants plays every seed in both colours, each game a lockstep match in a
// worker process (the trials' pool). DIR keeps settings.json (what is
// played), games.csv (a row per game, appended as each ends: a stopped
// tournament goes on where it stopped), standings.json and index.html (the
// standings and the games, each linked to its replay page with --replays).

#include <cstdint>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "lynxstack/api/bad_request.h"
#include "lynxstack/api/team_policy.h"

namespace lynxstack::api {

struct TournamentRequest {
  std::vector<std::string> entrants;  // built-in policies, script folders or files, script:PATH
  std::uint64_t first_seed = 1, last_seed = 1;
  std::string out;  // the directory (required)
  std::string sensing = "camera";
  double duration_s = 60.0;
  int jobs = 0;                 // worker processes at once; 0: one per core
  std::string shard;            // "K/N": only the games g with g % N == K - 1
  bool replays = false;         // each game's replay and replay page, in DIR/replays
  double time_limit_s = 600.0;  // a game's wall time before its worker is killed
  ScriptSettings script{"lockstep"};
};

// An entrant as played: its name in the standings and its policy's name.
struct Entrant {
  std::string name;    // "optimal", or a script's folder ("team_final")
  std::string policy;  // "optimal", "script:/abs/team_final/final.py"
};

// Game g of a tournament: its pairing, colours and seed.
struct GameSpec {
  int index = 0;
  std::size_t red = 0, blue = 0;  // entrants' indices
  std::uint64_t seed = 1;
};

// One game's row of games.csv.
struct GameRow {
  int game = 0;
  std::uint64_t seed = 1;
  std::string red, blue;      // entrants' names
  std::string status = "ok";  // ok, or what went wrong (timeout, crashed: ...)
  int red_score = 0, blue_score = 0;
  std::string winner;    // red, blue or tie
  std::string tiebreak;  // what decided it (score, max_altitude, ..., tie)
  // Each team's statistics from the world (match/world_statistics.h) and,
  // for a script, how it ended ("exit 0"; empty for a built-in).
  struct Team {
    int grasps = 0, turntable_grasps = 0, goal_places = 0, drops = 0, knocked_out = 0;
    std::string script_exit;
  } red_team, blue_team;
  int arm_contacts = 0;
  double wall_time_s = 0.0;  // a timing, not part of what the seeds decide
};

struct Standing {
  std::string entrant;
  int played = 0, wins = 0, draws = 0, losses = 0;
  long points_for = 0, points_against = 0;
  double mean_margin = 0.0;
  double rating = 0.0, rating_std = 0.0;  // Bradley-Terry, in Elo points (RatingsOf)
};

struct TournamentPlan {
  std::vector<Entrant> entrants;
  std::vector<GameSpec> games;  // every game of the tournament
  int k = 1, n = 1;             // the shard
};

// The plan a request plays; BadRequest naming the flag otherwise.
TournamentPlan CheckTournamentRequest(const TournamentRequest& request);

struct TournamentResult {
  std::vector<GameRow> games;       // in game order: those of the shard played so far
  std::vector<Standing> standings;  // best first
  int total_games = 0;              // in the tournament (all shards)
  nlohmann::ordered_json json;      // standings.json: what --json prints
};

// Plays the shard's games not yet in DIR/games.csv (a stopped run goes on),
// progress on progress_out, then writes the standings and the page. A DIR
// of another tournament is refused (BadRequest). Throws Stopped (Ctrl-C)
// with the games played so far kept.
TournamentResult RunTournament(const TournamentRequest& request, const TournamentPlan& plan,
                               std::FILE* progress_out);

// Joins shards' directories (each a --shard K/N run of one tournament)
// into out_dir, as one unsharded run would have written it (its page
// without links: the replays stay in the shards' directories). BadRequest
// for shards of different tournaments or a game in two.
TournamentResult MergeTournaments(const std::vector<std::string>& dirs, const std::string& out_dir);

// The standings of `games` (each team's row: played, wins, draws, ...,
// Bradley-Terry ratings), best first; the same games in any order give
// the same standings.
std::vector<Standing> StandingsOf(const std::vector<Entrant>& entrants,
                                  const std::vector<GameRow>& games);

// games.csv's header and a row; a row read back (nullopt if malformed).
std::string GameCsvHeader();
std::string GameCsvRow(const GameRow& row);
std::optional<GameRow> ParseGameCsvRow(const std::string& line);

// index.html: the standings and every game, linked to its replay page.
std::string TournamentPage(const std::vector<Entrant>& entrants,
                           const std::vector<Standing>& standings,
                           const std::vector<GameRow>& games, bool replays);

}  // namespace lynxstack::api
