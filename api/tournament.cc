#include "lynxstack/api/tournament.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <thread>

#include "lynxstack/api/match_request.h"
#include "lynxstack/api/replay_page.h"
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
  return {{"entrants", entrants},      {"seeds", {r.first_seed, r.last_seed}},
          {"sensing", r.sensing},      {"duration_s", r.duration_s},
          {"compat", r.script.compat}, {"clock", "lockstep"},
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

// The rows already in games.csv (a line cut short by a kill is dropped).
std::vector<GameRow> ReadGames(const fs::path& csv) {
  std::vector<GameRow> rows;
  std::ifstream in(csv);
  std::string line;
  if (!std::getline(in, line) || line != GameCsvHeader()) return rows;
  while (std::getline(in, line)) {
    if (in.eof()) break;  // no newline after it: cut short
    if (auto row = ParseGameCsvRow(line)) rows.push_back(*row);
  }
  return rows;
}

void WriteText(const fs::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!out) throw BadRequest("tournament: cannot write " + path.string());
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
  CheckScriptSettings(r.script);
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
  // Every pairing, every seed, both colours: game g's place in the order is
  // fixed by the entrants and seeds alone.
  int index = 0;
  for (std::size_t a = 0; a < p.entrants.size(); ++a) {
    for (std::size_t b = a + 1; b < p.entrants.size(); ++b) {
      for (std::uint64_t seed = r.first_seed; seed <= r.last_seed; ++seed) {
        p.games.push_back({index++, a, b, seed});
        p.games.push_back({index++, b, a, seed});
      }
    }
  }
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
  std::vector<GameRow> games = ReadGames(csv);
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
      [&](int i) { return GameCsvRow(Play(r, p, p.games[std::size_t(i)], out)); },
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
  std::vector<GameRow> games;
  std::vector<bool> seen;
  for (const std::string& d : dirs) {
    std::ifstream in(fs::path(d) / "settings.json");
    nlohmann::ordered_json s = nlohmann::ordered_json::parse(in, nullptr, false);
    if (!s.is_object() || !s.contains("entrants") || !s.contains("games") || !s.contains("shard")) {
      throw BadRequest("tournament merge: " + d + "/settings.json: not a tournament's");
    }
    s.erase("shard");
    if (first.is_null()) {
      first = s;
      seen.assign(s["games"].get<std::size_t>(), false);
    } else if (s != first) {
      throw BadRequest("tournament merge: " + d + " is a shard of another tournament");
    }
    for (const GameRow& g : ReadGames(fs::path(d) / "games.csv")) {
      if (g.game < 0 || std::size_t(g.game) >= seen.size() || seen[std::size_t(g.game)]) {
        throw BadRequest("tournament merge: " + d + ": game " + std::to_string(g.game) +
                         " is out of range or in two shards");
      }
      seen[std::size_t(g.game)] = true;
      games.push_back(g);
    }
  }
  std::vector<Entrant> entrants;
  for (const auto& e : first["entrants"]) {
    entrants.push_back({e["name"].get<std::string>(), e["policy"].get<std::string>()});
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
  return Conclude(entrants, games, int(seen.size()), /*replays=*/false, out);
}

}  // namespace lynxstack::api
