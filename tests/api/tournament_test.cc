// The tournament's standings (Bradley-Terry against its closed forms) and
// its files (games.csv's rows read back, the page escaped).

#include "lynxstack/api/tournament.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace lynxstack::api {
namespace {

const std::vector<Entrant> kTwo = {{"a", "optimal"}, {"b", "seed"}};

GameRow Game(int index, const std::string& red, const std::string& blue, int red_score,
             int blue_score) {
  GameRow g;
  g.game = index;
  g.red = red;
  g.blue = blue;
  g.red_score = red_score;
  g.blue_score = blue_score;
  g.winner = red_score > blue_score ? "red" : red_score < blue_score ? "blue" : "tie";
  g.tiebreak = red_score != blue_score ? "score" : "tie";
  return g;
}

// a beats b in `a_wins` of `n` games, in alternating colours.
std::vector<GameRow> Record(int n, int a_wins) {
  std::vector<GameRow> games;
  for (int i = 0; i < n; ++i) {
    const bool a_red = i % 2 == 0, a_won = i < a_wins;
    games.push_back(a_red ? Game(i, "a", "b", a_won ? 10 : 5, a_won ? 5 : 10)
                          : Game(i, "b", "a", a_won ? 5 : 10, a_won ? 10 : 5));
  }
  return games;
}

const Standing& Of(const std::vector<Standing>& s, const std::string& name) {
  return *std::find_if(s.begin(), s.end(), [&](const Standing& x) { return x.entrant == name; });
}

// Three to one: the maximum likelihood's difference is 400 log10(3) = 190.85
// Elo points; the prior (N(0, 4^2) on each strength) pulls it in by the
// score's curvature: d = ln 3 - (d / 32) / (40 p (1 - p)) = 1.0940, 190.0.
TEST(TournamentStandings, ThreeWinsInFourAre190EloPoints) {
  const std::vector<Standing> s = StandingsOf(kTwo, Record(40, 30));
  EXPECT_EQ(s[0].entrant, "a");
  EXPECT_NEAR(Of(s, "a").rating - Of(s, "b").rating, 190.0, 0.2);
  EXPECT_NEAR(Of(s, "a").rating + Of(s, "b").rating, 0.0, 1e-9);
  EXPECT_EQ(Of(s, "a").wins, 30);
  EXPECT_EQ(Of(s, "a").losses, 10);
  EXPECT_EQ(Of(s, "a").points_for, 30 * 10 + 10 * 5);
  EXPECT_NEAR(Of(s, "a").mean_margin, (30 * 5 - 10 * 5) / 40.0, 1e-12);
}

// The centred rating's deviation: for two even entrants after n games,
// Var(d) = 1 / (n / 4 + 1 / 32) and each rating is d / 2, so std = 173.7 /
// sqrt(n + 1 / 8): it shrinks as 1 / sqrt(n), not to the prior's floor.
TEST(TournamentStandings, TheUncertaintyShrinksAsOneOverTheRootOfTheGames) {
  for (int n : {40, 160, 4000}) {
    const std::vector<Standing> s = StandingsOf(kTwo, Record(n, n / 2));
    EXPECT_NEAR(s[0].rating, 0.0, 1e-6) << n;
    EXPECT_NEAR(s[0].rating_std, 173.7178 / std::sqrt(n + 0.125), 0.01) << n;
  }
}

TEST(TournamentStandings, AllWinsStayFiniteAndTheOrderOfTheGamesDoesNotMatter) {
  std::vector<GameRow> games = Record(12, 12);
  games.push_back(Game(12, "a", "b", 3, 3));  // a draw
  GameRow failed = Game(13, "b", "a", 0, 0);
  failed.status = "timeout";  // no result: counted for neither
  games.push_back(failed);
  const std::vector<Standing> before = StandingsOf(kTwo, games);
  EXPECT_TRUE(std::isfinite(before[0].rating) && before[0].rating > 200.0);
  EXPECT_EQ(Of(before, "a").played, 13);
  EXPECT_EQ(Of(before, "a").draws, 1);
  std::mt19937 rng(7);
  std::shuffle(games.begin(), games.end(), rng);
  const std::vector<Standing> after = StandingsOf(kTwo, games);
  for (std::size_t i = 0; i < before.size(); ++i) {
    EXPECT_EQ(after[i].entrant, before[i].entrant);
    EXPECT_EQ(after[i].rating, before[i].rating);
    EXPECT_EQ(after[i].rating_std, before[i].rating_std);
  }
}

TEST(TournamentFiles, ARowReadsBackAsItWasWritten) {
  GameRow g = Game(17, "team_a", "seed", 42, 17);
  g.seed = 20003;
  g.red_team = {4, 1, 3, 1, 0, "exit 0"};
  g.blue_team = {6, 2, 6, 0, 1, ""};
  g.arm_contacts = 2;
  g.wall_time_s = 3.25;
  const std::optional<GameRow> back = ParseGameCsvRow(GameCsvRow(g));
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(GameCsvRow(*back), GameCsvRow(g));
  EXPECT_EQ(back->red_team.script_exit, "exit 0");
  EXPECT_EQ(back->blue_team.knocked_out, 1);
  g.status = "crashed: signal 11, a core";  // a comma cannot split the row
  EXPECT_EQ(ParseGameCsvRow(GameCsvRow(g))->status, "crashed: signal 11; a core");
  EXPECT_FALSE(ParseGameCsvRow("17,20003,a,b").has_value());
  std::string bad_winner = GameCsvRow(Game(1, "a", "b", 1, 0));
  bad_winner.replace(bad_winner.find(",red,"), 5, ",pink,");
  EXPECT_FALSE(ParseGameCsvRow(bad_winner).has_value());
}

TEST(TournamentFiles, ThePageEscapesNamesAndLinksOnlyGamesThatEnded) {
  const std::vector<Entrant> entrants = {{"<b>x</b>", "script:/x/final.py"}, {"seed", "seed"}};
  std::vector<GameRow> games = {Game(0, "<b>x</b>", "seed", 1, 2),
                                Game(1, "seed", "<b>x</b>", 2, 1)};
  games[1].status = "timeout";
  const std::string page = TournamentPage(entrants, StandingsOf(entrants, games), games, true);
  EXPECT_EQ(page.find("<b>x"), std::string::npos);
  EXPECT_NE(page.find("&lt;b&gt;x&lt;/b&gt;"), std::string::npos);
  EXPECT_NE(page.find("href=\"replays/game-0000.html\""), std::string::npos);
  EXPECT_EQ(page.find("game-0001.html"), std::string::npos);
}

}  // namespace
}  // namespace lynxstack::api
