// games.csv's rows, and the tournament's page (index.html): a static page,
// no script, each game linked to its replay page when there are replays.

#include <cstdio>
#include <sstream>

#include "lynxstack/api/tournament.h"

namespace lynxstack::api {
namespace {

constexpr const char* kTeamColumns[] = {"grasps", "turntable_grasps", "goal_places",
                                        "drops",  "knocked_out",      "script_exit"};

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> fields(1);
  for (char c : line) {
    if (c == ',') {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  return fields;
}

// A field as written: no comma or line break can end up in one.
std::string Field(std::string text) {
  for (char& c : text) {
    if (c == ',' || c == '\n' || c == '\r' || c == '"') c = ';';
  }
  return text;
}

std::string Html(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string Format(const char* format, double x) {
  char text[64];
  std::snprintf(text, sizeof text, format, x);
  return text;
}

}  // namespace

std::string GameCsvHeader() {
  std::string h = "game,seed,red,blue,status,red_score,blue_score,winner,tiebreak";
  for (const char* team : {"red", "blue"}) {
    for (const char* c : kTeamColumns) h += std::string(",") + team + "_" + c;
  }
  return h + ",arm_contacts,wall_time_s";
}

std::string GameCsvRow(const GameRow& r) {
  std::ostringstream out;
  out << r.game << ',' << r.seed << ',' << Field(r.red) << ',' << Field(r.blue) << ','
      << Field(r.status) << ',' << r.red_score << ',' << r.blue_score << ',' << r.winner << ','
      << r.tiebreak;
  for (const GameRow::Team* t : {&r.red_team, &r.blue_team}) {
    out << ',' << t->grasps << ',' << t->turntable_grasps << ',' << t->goal_places << ','
        << t->drops << ',' << t->knocked_out << ',' << Field(t->script_exit);
  }
  out << ',' << r.arm_contacts << ',' << Format("%.3f", r.wall_time_s);
  return out.str();
}

std::optional<GameRow> ParseGameCsvRow(const std::string& line) {
  const std::vector<std::string> f = Split(line);
  if (f.size() != Split(GameCsvHeader()).size()) return std::nullopt;
  try {
    GameRow r;
    std::size_t i = 0;
    r.game = std::stoi(f[i++]);
    r.seed = std::stoull(f[i++]);
    r.red = f[i++];
    r.blue = f[i++];
    r.status = f[i++];
    r.red_score = std::stoi(f[i++]);
    r.blue_score = std::stoi(f[i++]);
    r.winner = f[i++];
    r.tiebreak = f[i++];
    for (GameRow::Team* t : {&r.red_team, &r.blue_team}) {
      t->grasps = std::stoi(f[i++]);
      t->turntable_grasps = std::stoi(f[i++]);
      t->goal_places = std::stoi(f[i++]);
      t->drops = std::stoi(f[i++]);
      t->knocked_out = std::stoi(f[i++]);
      t->script_exit = f[i++];
    }
    r.arm_contacts = std::stoi(f[i++]);
    r.wall_time_s = std::stod(f[i++]);
    if (r.winner != "red" && r.winner != "blue" && r.winner != "tie") return std::nullopt;
    return r;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

std::string TournamentPage(const std::vector<Entrant>& entrants,
                           const std::vector<Standing>& standings,
                           const std::vector<GameRow>& games, bool replays) {
  std::ostringstream out;
  out << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
         "<title>lynxstack tournament</title><style>"
         "body{font-family:sans-serif;margin:2em}table{border-collapse:collapse;margin:1em 0}"
         "td,th{border:1px solid #bbb;padding:2px 8px;text-align:right}"
         "td:first-child,th:first-child{text-align:left}</style></head><body>\n"
         "<h1>Tournament</h1>\n<p>Entrants:";
  for (const Entrant& e : entrants) out << " <code>" << Html(e.name) << "</code>";
  out << ". Ratings: Bradley-Terry, in Elo points, with one standard deviation.</p>\n"
         "<h2>Standings</h2>\n<table id=\"standings\"><tr><th>entrant</th><th>played</th>"
         "<th>wins</th><th>draws</th><th>losses</th><th>points for</th><th>points against</th>"
         "<th>mean margin</th><th>rating</th></tr>\n";
  for (const Standing& s : standings) {
    out << "<tr class=\"standing\"><td>" << Html(s.entrant) << "</td><td>" << s.played
        << "</td><td>" << s.wins << "</td><td>" << s.draws << "</td><td>" << s.losses << "</td><td>"
        << s.points_for << "</td><td>" << s.points_against << "</td><td>"
        << Format("%.1f", s.mean_margin) << "</td><td>" << Format("%.0f", s.rating) << " &plusmn; "
        << Format("%.0f", s.rating_std) << "</td></tr>\n";
  }
  out << "</table>\n<h2>Games</h2>\n<table id=\"games\"><tr><th>game</th><th>seed</th>"
         "<th>red</th><th>blue</th><th>score</th><th>winner</th><th>decided by</th>"
         "<th>replay</th></tr>\n";
  for (const GameRow& g : games) {
    out << "<tr class=\"game\"><td>" << g.game << "</td><td>" << g.seed << "</td><td>"
        << Html(g.red) << "</td><td>" << Html(g.blue) << "</td><td>" << g.red_score << " - "
        << g.blue_score << "</td><td>" << Html(g.status == "ok" ? g.winner : g.status)
        << "</td><td>" << Html(g.tiebreak) << "</td><td>";
    if (replays && g.status == "ok") {
      char name[64];
      std::snprintf(name, sizeof name, "replays/game-%04d.html", g.game);
      out << "<a href=\"" << name << "\">watch</a>";
    }
    out << "</td></tr>\n";
  }
  out << "</table>\n</body></html>\n";
  return out.str();
}

}  // namespace lynxstack::api
