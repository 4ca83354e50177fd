#include "lynxstack/api/json.h"

#include <algorithm>
#include <numeric>

namespace lynxstack::api {

using json = nlohmann::ordered_json;

json ToJson(const Eigen::VectorXd& v) {
  json out = json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back(v[i]);
  return out;
}

json ToJson(const Eigen::MatrixXd& M) {
  json out = json::array();
  for (Eigen::Index r = 0; r < M.rows(); ++r)
    out.push_back(ToJson(Eigen::VectorXd(M.row(r).transpose())));
  return out;
}

json PoseToJson(const Eigen::Isometry3d& X) {
  return {{"p", ToJson(Eigen::VectorXd(X.translation()))},
          {"R", ToJson(Eigen::MatrixXd(X.linear()))}};
}

namespace {

json TeamToJson(const MatchScore& match, Team team) {
  const TeamScore& t = match.team(team);
  json blocks = json::array();
  for (const BlockScore& b : match.blocks) {
    if (b.scored_for != team) continue;
    blocks.push_back({{"name", b.name},
                      {"kind", ToString(b.kind)},
                      {"value", b.value},
                      {"altitude_mm", b.altitude_mm},
                      {"side_bonus", b.side_bonus},
                      {"points", b.points}});
  }
  return {{"score", t.score},
          {"max_altitude_mm", t.max_altitude_mm},
          {"num_dynamic", t.num_dynamic},
          {"side_bonus_sum", t.side_bonus_sum},
          {"num_blocks", t.num_blocks},
          {"blocks", blocks}};
}

}  // namespace

json MatchScoreToJson(const MatchScore& match) {
  json out;
  out["rule"] = ToString(match.rule);
  out["red"] = TeamToJson(match, Team::kRed);
  out["blue"] = TeamToJson(match, Team::kBlue);
  out["winner"] = ToString(match.winner);
  // null when the scores differ; else the tie-break that decided, or "tie".
  out["tiebreak"] =
      match.decided_by == DecidedBy::kScore ? json(nullptr) : json(ToString(match.decided_by));
  json unscored = json::array();
  for (const BlockScore& b : match.blocks) {
    if (b.in_goal_box && !b.scored_for) unscored.push_back(b.name);
  }
  if (match.rule == ScoringRule::kSupported) out["unsupported_in_goal"] = unscored;
  return out;
}

double Total(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0); }

double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double pos = q * double(v.size() - 1);
  const std::size_t i = std::size_t(pos);
  const double w = pos - double(i);
  return i + 1 < v.size() ? (1 - w) * v[i] + w * v[i + 1] : v[i];
}

}  // namespace lynxstack::api
