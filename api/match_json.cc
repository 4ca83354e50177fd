#include "lynxstack/api/match_json.h"

#include "lynxstack/api/json.h"

namespace lynxstack::api {

nlohmann::ordered_json SolvesToJson(const control::SolveStatistics& k) {
  return {{"solves", k.ms.size()},
          {"failures", k.failures},
          {"median_ms", Quantile(k.ms, 0.5)},
          {"p90_ms", Quantile(k.ms, 0.9)},
          {"p99_ms", Quantile(k.ms, 0.99)},
          {"max_ms", Quantile(k.ms, 1.0)},
          {"total_ms", Total(k.ms)}};
}

namespace {

nlohmann::ordered_json TeamToJson(const match::TeamResult& team, const TeamScore& score,
                                  const MatchScore& match, Team t) {
  const control::PolicyStatistics& s = team.stats;
  nlohmann::ordered_json j;
  j["policy"] = !team.script                ? control::ToString(team.policy)
                : team.script->path.empty() ? "external"
                                            : "script:" + team.script->path;
  j["score"] = score.score;
  j["picks_attempted"] = s.picks_attempted;
  j["picks_succeeded"] = s.picks_succeeded;
  j["interceptions_attempted"] = s.interceptions_attempted;
  j["interceptions_closed"] = s.interceptions_closed;
  j["interceptions_succeeded"] = s.interceptions_succeeded;
  j["places_attempted"] = s.places_attempted;
  j["places_succeeded"] = s.places_succeeded;
  j["drops"] = s.drops;
  j["towers_toppled"] = s.towers_toppled;
  j["towers_started"] = s.towers_started;
  j["regrasps"] = s.regrasps;
  j["goal_picks"] = s.goal_picks;
  j["nudges_attempted"] = s.nudges_attempted;
  j["nudges_succeeded"] = s.nudges_succeeded;
  j["collisions"] = s.collisions;
  j["skill_failures"] = s.skill_failures;
  j["safe_holds"] = s.safe_holds;
  j["commands_held"] = {{"non_finite", team.guard.non_finite},
                        {"out_of_limit", team.guard.out_of_limit}};
  nlohmann::ordered_json by_kind = nlohmann::ordered_json::object();
  for (const auto& [kind, k] : s.solves_by_kind) by_kind[kind] = SolvesToJson(k);
  j["planner"] = {{"solves", s.planner_solve_ms.size()},
                  {"failures", s.planner_failures},
                  {"median_ms", Quantile(s.planner_solve_ms, 0.5)},
                  {"p90_ms", Quantile(s.planner_solve_ms, 0.9)},
                  {"max_ms", Quantile(s.planner_solve_ms, 1.0)},
                  {"total_ms", Total(s.planner_solve_ms)},
                  {"by_kind", by_kind}};
  j["estimator"] = {{"updates", s.estimator_updates},
                    {"median_ms", Quantile(s.estimator_update_ms, 0.5)},
                    {"p90_ms", Quantile(s.estimator_update_ms, 0.9)},
                    {"total_ms", Total(s.estimator_update_ms)}};
  // The policy's time per tick as the match measured it, and where it went:
  // the estimator's updates, the planners' solves, and the rest of the
  // policy's own Step (its decisions: memory, skills, IK and clearance
  // checks), when the policy times its Step.
  const double estimator_ms = Total(s.estimator_update_ms);
  const double planners_ms = Total(s.planner_solve_ms);
  j["controller"] = {
      {"ticks", team.controller_ms.size()},
      {"total_ms", Total(team.controller_ms)},
      {"median_ms", Quantile(team.controller_ms, 0.5)},
      {"p99_ms", Quantile(team.controller_ms, 0.99)},
      {"max_ms", Quantile(team.controller_ms, 1.0)},
      {"estimator_ms", estimator_ms},
      {"planners_ms", planners_ms},
      {"decisions_ms",
       s.step_ms.empty() ? nlohmann::ordered_json(nullptr)
                         : nlohmann::ordered_json(Total(s.step_ms) - estimator_ms - planners_ms)}};
  const match::WorldStatistics& w = team.world;
  nlohmann::ordered_json scoring = nlohmann::ordered_json::array();
  for (const match::ScoringBlockTime& b : w.scoring) {
    scoring.push_back(
        {{"block", b.block}, {"t_s", b.t_s ? nlohmann::ordered_json(*b.t_s) : nullptr}});
  }
  j["world"] = {{"grasps", w.grasps},
                {"turntable_grasps", w.turntable_grasps},
                {"goal_places", w.goal_places},
                {"drops", w.drops},
                {"knocked_out", w.knocked_out},
                {"arm_contacts", w.arm_contacts},
                {"scoring", scoring}};
  nlohmann::ordered_json blocks = nlohmann::ordered_json::array();
  for (const BlockScore& b : match.blocks) {
    if (b.scored_for != t) continue;
    blocks.push_back({{"name", b.name},
                      {"kind", ToString(b.kind)},
                      {"altitude_mm", b.altitude_mm},
                      {"side_bonus", b.side_bonus},
                      {"points", b.points}});
  }
  j["blocks"] = blocks;
  if (team.script) {
    const team::ScriptReport& r = *team.script;
    j["script"] = {{"path", r.path},
                   {"exit", r.exit},
                   {"error", r.error},
                   {"failure", r.failure},
                   {"ended_s", r.ended_s ? nlohmann::ordered_json(*r.ended_s) : nullptr},
                   {"commands", r.commands},
                   {"malformed", r.malformed},
                   {"compat", r.compat.empty() ? nlohmann::ordered_json(nullptr)
                                               : nlohmann::ordered_json(r.compat)},
                   {"ragged_arrays", r.ragged_arrays},
                   {"log_dropped_bytes", r.log_dropped_bytes},
                   {"log", r.log_path}};
  }
  return j;
}

}  // namespace

nlohmann::ordered_json MatchResultToJson(const match::MatchResult& r,
                                         const MatchJsonSettings& settings) {
  nlohmann::ordered_json out;
  out["seed"] = settings.seed;
  out["duration_s"] = settings.duration_s;
  out["sensing"] = settings.sensing;
  out["fault"] = settings.fault;
  out["red"] = TeamToJson(r.red, r.score.red, r.score, Team::kRed);
  out["blue"] = TeamToJson(r.blue, r.score.blue, r.score, Team::kBlue);
  out["winner"] = ToString(r.score.winner);
  out["tiebreak"] = r.score.decided_by == DecidedBy::kScore
                        ? nlohmann::ordered_json(nullptr)
                        : nlohmann::ordered_json(ToString(r.score.decided_by));
  out["wall_time_s"] = r.wall_time_s;
  out["clock"] = team::ToString(settings.clock);
  if (r.realtime_max_late_s) out["realtime_max_late_ms"] = 1e3 * *r.realtime_max_late_s;
  return out;
}

}  // namespace lynxstack::api
