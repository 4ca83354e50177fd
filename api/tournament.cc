#include "lynxstack/api/tournament.h"

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <thread>

#include "lynxstack/api/match_request.h"
#include "lynxstack/api/replay_page.h"
#include "lynxstack/core/stop_request.h"
#include "lynxstack/match/match.h"
#include "lynxstack/match/policy_factory.h"
#include "lynxstack/trials/progress.h"
#include "lynxstack/trials/worker_pool.h"

namespace lynxstack::api {
namespace fs = std::filesystem;
namespace {

constexpr std::uint64_t kMaxSeeds = 100000;
constexpr double kReplayPageFps = 25.0;

// An entrant by what names it: a built-in policy, script:PATH, a script
// file, or a folder holding final.py.
Entrant EntrantOf(const std::string& text) {
  control::PolicyKind kind;
  std::string path, why;
  std::string policy = text;
  if (text.rfind("script:", 0) != 0 && !match::ParsePolicyName(text, &kind, &path, &why)) {
    const fs::path p(text);
    if (fs::is_directory(p) && fs::exists(p / "final.py")) {
      policy = "script:" + fs::absolute(p / "final.py").lexically_normal().string();
    } else if (fs::is_regular_file(p)) {
      policy = "script:" + fs::absolute(p).lexically_normal().string();
    } else {
      throw BadRequest("tournament: ENTRANT '" + text +
                       "': not a built-in policy (optimal, seed, none, sweeper, rammer, parker, "
                       "swinger, hoverer), a script file or a folder with final.py");
    }
  }
  if (!match::ParsePolicyName(policy, &kind, &path, &why)) {
    throw BadRequest("tournament: ENTRANT '" + text + "': " + why);
  }
  if (kind != control::PolicyKind::kScript) return {text, policy};
  const fs::path script = fs::absolute(path).lexically_normal();
  const std::string name = script.filename() == "final.py"
                               ? script.parent_path().filename().string()
                               : script.stem().string();
  return {name, "script:" + script.string()};
}

nlohmann::ordered_json SettingsOf(const TournamentRequest& r, const TournamentPlan& p) {
  nlohmann::ordered_json entrants = nlohmann::ordered_json::array();
  for (const Entrant& e : p.entrants) entrants.push_back({{"name", e.name}, {"policy", e.policy}});
  // Everything that can change a game's row: a run that goes on must match.
  return {{"entrants", entrants},
          {"seeds", {r.first_seed, r.last_seed}},
          {"sensing", r.sensing},
          {"duration_s", r.duration_s},
          {"clock", "lockstep"},
          {"compat", r.script.compat},
          {"python", r.script.python},
          {"script_timeout_s", r.script.timeout_s},
          {"script_log_mb", r.script.log_mb},
          {"script_memory_mb", r.script.memory_mb},
          {"time_limit_s", r.time_limit_s},
          {"replays", r.replays},
          {"games", p.games.size()}};
}

GameRow Play(const TournamentRequest& r, const TournamentPlan& p, const GameSpec& g,
             const fs::path& out) {
  MatchRequest m;
  m.red = p.entrants[g.red].policy;
  m.blue = p.entrants[g.blue].policy;
  m.blue_given = true;
  m.seed = g.seed;
  m.duration_s = r.duration_s;
  m.sensing = r.sensing;
  m.script = r.script;
  m.script.clock = "lockstep";
  char stem[32];
  std::snprintf(stem, sizeof stem, "game-%04d", g.index);
  if (r.replays) m.replay = (out / "replays" / (std::string(stem) + ".jsonl")).string();
  match::MatchOptions o = MatchOptionsFor(m);
  for (match::PolicyOptions* team : {&o.red_options, &o.blue_options}) {
    const bool red = team == &o.red_options;
    team->script.log_path =
        (out / "scripts" / (std::string(stem) + (red ? ".red.log" : ".blue.log"))).string();
  }
  const match::MatchResult result = match::PlayMatch(o);
  if (r.replays) {
    std::ofstream page(out / "replays" / (std::string(stem) + ".html"));
    page << ReplayPage(PackReplay(m.replay, kReplayPageFps));
  }
  GameRow row;
  row.game = g.index;
  row.seed = g.seed;
  row.red = p.entrants[g.red].name;
  row.blue = p.entrants[g.blue].name;
  row.red_score = result.score.red.score;
  row.blue_score = result.score.blue.score;
  row.winner = ToString(result.score.winner);
  row.tiebreak = ToString(result.score.decided_by);
  for (const auto& [team, to] :
       {std::pair{&result.red, &row.red_team}, std::pair{&result.blue, &row.blue_team}}) {
    const match::WorldStatistics& w = team->world;
    *to = {w.grasps, w.turntable_grasps, w.goal_places,
           w.drops,  w.knocked_out,      team->script ? team->script->exit : std::string()};
  }
  row.arm_contacts = result.red.world.arm_contacts;
  row.wall_time_s = result.wall_time_s;
  return row;
}

// The rows in games.csv (none if there is no file; a line cut short by a
// kill is dropped). BadRequest for a file that is not a tournament's.
std::vector<GameRow> ReadGames(const fs::path& csv) {
  std::vector<GameRow> rows;
  std::ifstream in(csv);
  if (!in) return rows;
  std::string line;
  if (std::getline(in, line) && line != GameCsvHeader()) {
    throw BadRequest("tournament: " + csv.string() + ":1: not games.csv's header");
  }
  for (int n = 2; std::getline(in, line); ++n) {
    if (in.eof()) break;  // no newline after it: cut short
    const std::optional<GameRow> row = ParseGameCsvRow(line);
    if (!row) {
      throw BadRequest("tournament: " + csv.string() + ":" + std::to_string(n) +
                       ": not a game's row");
    }
    rows.push_back(*row);
  }
  return rows;
}

// Written whole or not at all (a temporary beside it, renamed over it).
void WriteText(const fs::path& path, const std::string& text) {
  const fs::path temporary = path.string() + ".tmp";
  {
    std::ofstream out(temporary);
    out << text;
    if (!out) throw BadRequest("tournament: cannot write " + temporary.string());
  }
  std::error_code ec;
  fs::rename(temporary, path, ec);
  if (ec) throw BadRequest("tournament: cannot write " + path.string() + ": " + ec.message());
}

// Every pairing, every seed, both colours: game g's place in the order is
// fixed by the number of entrants and the seeds alone.
std::vector<GameSpec> GamesOf(std::size_t entrants, std::uint64_t first, std::uint64_t last) {
  std::vector<GameSpec> games;
  int index = 0;
  for (std::size_t a = 0; a < entrants; ++a) {
    for (std::size_t b = a + 1; b < entrants; ++b) {
      for (std::uint64_t seed = first; seed <= last; ++seed) {
        games.push_back({index++, a, b, seed});
        games.push_back({index++, b, a, seed});
      }
    }
  }
  return games;
}

// The standings of the games, standings.json and index.html.
TournamentResult Conclude(const std::vector<Entrant>& entrants, std::vector<GameRow> games,
                          int total_games, bool replays, const fs::path& out) {
  std::sort(games.begin(), games.end(),
            [](const GameRow& a, const GameRow& b) { return a.game < b.game; });
  TournamentResult result;
  result.games = games;
  result.total_games = total_games;
  result.standings = StandingsOf(entrants, games);
  nlohmann::ordered_json names = nlohmann::ordered_json::array();
  for (const Entrant& e : entrants) names.push_back(e.name);
  nlohmann::ordered_json table = nlohmann::ordered_json::array();
  for (const Standing& s : result.standings) {
    table.push_back({{"entrant", s.entrant},
                     {"played", s.played},
                     {"wins", s.wins},
                     {"draws", s.draws},
                     {"losses", s.losses},
                     {"points_for", s.points_for},
                     {"points_against", s.points_against},
                     {"mean_margin", s.mean_margin},
                     {"rating", s.rating},
                     {"rating_std", s.rating_std}});
  }
  result.json = {{"entrants", names},
                 {"games", games.size()},
                 {"rating", "Bradley-Terry, Elo points"},
                 {"standings", table}};
  WriteText(out / "standings.json", result.json.dump(2) + "\n");
  WriteText(out / "index.html", TournamentPage(entrants, result.standings, games, replays));
  return result;
}

}  // namespace

TournamentPlan CheckTournamentRequest(const TournamentRequest& r) {
  if (r.out.empty()) throw BadRequest("tournament: --out DIR is required");
  if (r.entrants.size() < 2) throw BadRequest("tournament: at least two ENTRANTs");
  if (r.first_seed > r.last_seed || r.last_seed - r.first_seed >= kMaxSeeds) {
    throw BadRequest("tournament: --seeds: FIRST-LAST with FIRST <= LAST, at most " +
                     std::to_string(kMaxSeeds) + " seeds");
  }
  CheckDuration("tournament", r.duration_s);
  SensingNamed("tournament", r.sensing);
  if (r.jobs < 0) throw BadRequest("tournament: --jobs: not >= 0: " + std::to_string(r.jobs));
  if (!(r.time_limit_s > 0.0)) throw BadRequest("tournament: --time-limit: not > 0");
  CheckScriptSettings(r.script);
  if (r.script.clock != "lockstep") {
    throw BadRequest("tournament: --clock: a tournament's games are lockstep (repeatable)");
  }
  TournamentPlan p;
  for (const std::string& text : r.entrants) {
    const Entrant e = EntrantOf(text);
    for (const Entrant& other : p.entrants) {
      if (other.name == e.name) throw BadRequest("tournament: two entrants named '" + e.name + "'");
    }
    if (e.name.find_first_of(",\"\n\r") != std::string::npos) {
      throw BadRequest("tournament: ENTRANT '" + e.name + "': a comma, quote or line break");
    }
    p.entrants.push_back(e);
  }
  p.games = GamesOf(p.entrants.size(), r.first_seed, r.last_seed);
  if (!r.shard.empty()) {
    int k = 0, n = 0;
    char slash = 0, extra = 0;
    if (std::sscanf(r.shard.c_str(), "%d%c%d%c", &k, &slash, &n, &extra) != 3 || slash != '/' ||
        n < 1 || k < 1 || k > n) {
      throw BadRequest("tournament: --shard: not K/N with 1 <= K <= N: '" + r.shard + "'");
    }
    p.k = k;
    p.n = n;
  }
  return p;
}

TournamentResult RunTournament(const TournamentRequest& r, const TournamentPlan& p,
                               std::FILE* progress_out) {
  const fs::path out(r.out);
  std::error_code ec;
  for (const char* sub : {"", "scripts", "replays"}) fs::create_directories(out / sub, ec);
  if (ec) throw BadRequest("tournament: --out: cannot make the directory '" + r.out + "'");
  nlohmann::ordered_json settings = SettingsOf(r, p);
  settings["shard"] = {p.k, p.n};
  const fs::path settings_path = out / "settings.json";
  if (fs::exists(settings_path)) {  // going on: it must be this tournament
    std::ifstream in(settings_path);
    const nlohmann::ordered_json before = nlohmann::ordered_json::parse(in, nullptr, false);
    if (before != settings) {
      throw BadRequest("tournament: --out " + r.out +
                       " holds another tournament (its settings.json differs): use a new DIR");
    }
  }
  WriteText(settings_path, settings.dump(2) + "\n");
  const fs::path csv = out / "games.csv";
  std::vector<GameRow> games;
  for (const GameRow& g : ReadGames(csv)) {
    if (g.status == "ok") games.push_back(g);  // one that did not end is played again
  }
  {  // rewritten whole: the header, and the rows read (a cut line gone)
    std::string text = GameCsvHeader() + "\n";
    for (const GameRow& g : games) text += GameCsvRow(g) + "\n";
    WriteText(csv, text);
  }
  std::vector<bool> played(p.games.size(), false);
  for (const GameRow& g : games) {
    if (g.game >= 0 && std::size_t(g.game) < played.size()) played[std::size_t(g.game)] = true;
  }
  std::vector<int> tasks;
  for (const GameSpec& g : p.games) {
    if (g.index % p.n == p.k - 1 && !played[std::size_t(g.index)]) tasks.push_back(g.index);
  }
  const int jobs = r.jobs > 0 ? r.jobs : int(std::max(1u, std::thread::hardware_concurrency()));
  trials::Progress progress(int(tasks.size()), progress_out, "games");
  int done = 0;
  std::ofstream append(csv, std::ios::app);
  trials::RunInWorkers(
      tasks, jobs, r.time_limit_s,
      [&](int i) {
        // In the worker: a terminal's Ctrl-C reaches the whole process
        // group; the parent stops the tournament and kills its workers, so
        // no game is cut short and recorded.
        std::signal(SIGINT, SIG_IGN);
        ClearStopRequest();
        return GameCsvRow(Play(r, p, p.games[std::size_t(i)], out));
      },
      [&](int i, const trials::WorkerOutcome& o) {
        std::optional<GameRow> row;
        if (o.status == trials::WorkerOutcome::Status::kOk) row = ParseGameCsvRow(o.output);
        if (!row) {  // a game that did not end: a row that says why, no result
          const GameSpec& g = p.games[std::size_t(i)];
          row = GameRow{};
          row->game = i;
          row->seed = g.seed;
          row->red = p.entrants[g.red].name;
          row->blue = p.entrants[g.blue].name;
          row->winner = "tie";
          row->tiebreak = "none";
          row->status = o.status == trials::WorkerOutcome::Status::kTimeout ? "timeout"
                        : o.status == trials::WorkerOutcome::Status::kCrashed
                            ? "crashed: " + o.detail
                            : "failed: " + o.detail;
          row->wall_time_s = o.wall_time_s;
        }
        append << GameCsvRow(*row) << "\n" << std::flush;
        games.push_back(*row);
        progress.Done(++done);
      });
  progress.Finish();
  return Conclude(p.entrants, games, int(p.games.size()), r.replays, out);
}

TournamentResult MergeTournaments(const std::vector<std::string>& dirs,
                                  const std::string& out_dir) {
  nlohmann::ordered_json first;
  std::vector<Entrant> entrants;
  std::vector<GameSpec> plan;
  std::vector<GameRow> games;
  std::vector<bool> seen;
  std::vector<bool> shard_seen;
  for (const std::string& d : dirs) {
    const std::string where = "tournament merge: " + d + "/settings.json";
    std::ifstream in(fs::path(d) / "settings.json");
    nlohmann::ordered_json s = nlohmann::ordered_json::parse(in, nullptr, false);
    int k = 0, n = 0;
    try {
      k = s.at("shard").at(0).get<int>();
      n = s.at("shard").at(1).get<int>();
      s.erase("shard");
      if (first.is_null()) {
        first = s;
        for (const auto& e : s.at("entrants")) {
          entrants.push_back({e.at("name").get<std::string>(), e.at("policy").get<std::string>()});
        }
        plan = GamesOf(entrants.size(), s.at("seeds").at(0).get<std::uint64_t>(),
                       s.at("seeds").at(1).get<std::uint64_t>());
        seen.assign(plan.size(), false);
        shard_seen.assign(std::size_t(std::max(n, 1)), false);
      }
    } catch (const nlohmann::json::exception&) {
      throw BadRequest(where + ": not a tournament's");
    }
    if (s != first)
      throw BadRequest("tournament merge: " + d + " is a shard of another tournament");
    if (n != int(shard_seen.size()) || k < 1 || k > n || shard_seen[std::size_t(k - 1)]) {
      throw BadRequest(where + ": shard " + std::to_string(k) + "/" + std::to_string(n) +
                       " is not one of the others' N, or comes twice");
    }
    shard_seen[std::size_t(k - 1)] = true;
    for (const GameRow& g : ReadGames(fs::path(d) / "games.csv")) {
      const bool in_plan = g.game >= 0 && std::size_t(g.game) < plan.size();
      const GameSpec* spec = in_plan ? &plan[std::size_t(g.game)] : nullptr;
      if (!spec || g.game % n != k - 1 || g.seed != spec->seed ||
          g.red != entrants[spec->red].name || g.blue != entrants[spec->blue].name) {
        throw BadRequest("tournament merge: " + d + ": game " + std::to_string(g.game) +
                         " is not the tournament's game of that number in shard " +
                         std::to_string(k) + "/" + std::to_string(n));
      }
      seen[std::size_t(g.game)] = true;
      games.push_back(g);
    }
  }
  for (std::size_t k = 0; k < shard_seen.size(); ++k) {
    if (!shard_seen[k]) {
      throw BadRequest("tournament merge: shard " + std::to_string(k + 1) + "/" +
                       std::to_string(shard_seen.size()) + " is missing");
    }
  }
  for (std::size_t g = 0; g < seen.size(); ++g) {
    if (!seen[g]) {
      throw BadRequest("tournament merge: game " + std::to_string(g) +
                       " is in no shard's games.csv (run its shard again to go on)");
    }
  }
  const fs::path out(out_dir);
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw BadRequest("tournament merge: --out: cannot make '" + out_dir + "'");
  first["shard"] = {1, 1};
  WriteText(out / "settings.json", first.dump(2) + "\n");
  std::sort(games.begin(), games.end(),
            [](const GameRow& a, const GameRow& b) { return a.game < b.game; });
  std::string text = GameCsvHeader() + "\n";
  for (const GameRow& g : games) text += GameCsvRow(g) + "\n";
  WriteText(out / "games.csv", text);
  return Conclude(entrants, games, int(plan.size()), /*replays=*/false, out);
}

}  // namespace lynxstack::api
