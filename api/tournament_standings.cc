// The standings of a tournament's games, and its entrants' ratings.
//
// Ratings: the Bradley-Terry model, P(i beats j) = 1 / (1 + exp(t_j - t_i)),
// a draw counted as half a win for each (as Elo counts one), fitted by
// Newton's method to the maximum of the likelihood times a Gaussian prior
// t ~ N(0, kPriorSigma^2) on each strength. The prior keeps the ratings
// finite when an entrant wins every game (the likelihood alone would send it
// to infinity). The uncertainty is the Laplace approximation, the inverse of
// the posterior's curvature at its maximum, Sigma = (-H)^-1, of the ratings
// centred on their mean: the games say nothing about a shift of all the
// strengths together (only the prior does), and a rating is read against the
// others, so std_i = sqrt((P Sigma P)_ii) with P = I - 1 1^T / n. Reported in
// Elo points (400 / ln 10 per unit of t), so a difference of 400 is 10 to 1
// odds.

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <map>

#include "lynxstack/api/tournament.h"

namespace lynxstack::api {
namespace {

constexpr double kPriorSigma = 4.0;  // in units of t: about 700 Elo points
constexpr double kEloPerUnit = 400.0 / 2.302585092994046;
constexpr int kNewtonIterations = 100;

double Logistic(double x) { return 1.0 / (1.0 + std::exp(-x)); }

struct Outcome {
  std::size_t a = 0, b = 0;
  double a_score = 0.5;  // 1 a won, 0 b won, 0.5 a draw
};

// The posterior's mode and each strength's standard deviation.
void FitBradleyTerry(std::size_t n, const std::vector<Outcome>& outcomes, Eigen::VectorXd* t,
                     Eigen::VectorXd* std_t) {
  *t = Eigen::VectorXd::Zero(Eigen::Index(n));
  Eigen::MatrixXd minus_h(n, n);
  for (int iteration = 0; iteration < kNewtonIterations; ++iteration) {
    Eigen::VectorXd g = -*t / (kPriorSigma * kPriorSigma);
    minus_h =
        Eigen::MatrixXd::Identity(Eigen::Index(n), Eigen::Index(n)) / (kPriorSigma * kPriorSigma);
    for (const Outcome& o : outcomes) {
      const Eigen::Index a = Eigen::Index(o.a), b = Eigen::Index(o.b);
      const double p = Logistic((*t)(a) - (*t)(b));
      g(a) += o.a_score - p;
      g(b) -= o.a_score - p;
      const double w = p * (1.0 - p);
      minus_h(a, a) += w;
      minus_h(b, b) += w;
      minus_h(a, b) -= w;
      minus_h(b, a) -= w;
    }
    const Eigen::VectorXd step = minus_h.ldlt().solve(g);
    *t += step;
    if (step.cwiseAbs().maxCoeff() < 1e-12) break;
  }
  const Eigen::Index m = Eigen::Index(n);
  const Eigen::MatrixXd centre =
      Eigen::MatrixXd::Identity(m, m) - Eigen::MatrixXd::Constant(m, m, 1.0 / double(n));
  *std_t = (centre * minus_h.inverse() * centre).diagonal().cwiseMax(0.0).cwiseSqrt();
}

}  // namespace

std::vector<Standing> StandingsOf(const std::vector<Entrant>& entrants,
                                  const std::vector<GameRow>& games) {
  std::map<std::string, std::size_t> index;
  std::vector<Standing> table(entrants.size());
  for (std::size_t i = 0; i < entrants.size(); ++i) {
    index[entrants[i].name] = i;
    table[i].entrant = entrants[i].name;
  }
  std::vector<GameRow> ordered = games;  // the same standings whatever order they came in
  std::sort(ordered.begin(), ordered.end(),
            [](const GameRow& x, const GameRow& y) { return x.game < y.game; });
  std::vector<Outcome> outcomes;
  std::vector<double> margin_sum(entrants.size(), 0.0);
  for (const GameRow& g : ordered) {
    if (g.status != "ok" || !index.count(g.red) || !index.count(g.blue)) continue;
    const std::size_t r = index[g.red], b = index[g.blue];
    Outcome o{r, b, g.winner == "red" ? 1.0 : g.winner == "blue" ? 0.0 : 0.5};
    outcomes.push_back(o);
    for (const auto& [i, mine, theirs, won] :
         {std::tuple{r, g.red_score, g.blue_score, o.a_score},
          std::tuple{b, g.blue_score, g.red_score, 1.0 - o.a_score}}) {
      Standing& s = table[i];
      ++s.played;
      s.wins += won == 1.0;
      s.draws += won == 0.5;
      s.losses += won == 0.0;
      s.points_for += mine;
      s.points_against += theirs;
      margin_sum[i] += double(mine - theirs);
    }
  }
  Eigen::VectorXd t, std_t;
  FitBradleyTerry(entrants.size(), outcomes, &t, &std_t);
  for (std::size_t i = 0; i < table.size(); ++i) {
    table[i].mean_margin = table[i].played > 0 ? margin_sum[i] / table[i].played : 0.0;
    table[i].rating = kEloPerUnit * t(Eigen::Index(i));
    table[i].rating_std = kEloPerUnit * std_t(Eigen::Index(i));
  }
  // Ratings equal to a thousandth of a point are a tie (a symmetric record
  // may fit to ratings a rounding apart), broken by wins, then by name.
  std::sort(table.begin(), table.end(), [](const Standing& x, const Standing& y) {
    const long long rx = std::llround(x.rating * 1e3), ry = std::llround(y.rating * 1e3);
    if (rx != ry) return rx > ry;
    if (x.wins != y.wins) return x.wins > y.wins;
    return x.entrant < y.entrant;
  });
  return table;
}

}  // namespace lynxstack::api
