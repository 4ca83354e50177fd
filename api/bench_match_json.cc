#include "lynxstack/api/bench_match_json.h"

#include <algorithm>
#include <map>
#include <string>
#include <utility>

#include "lynxstack/api/json.h"
#include "lynxstack/api/match_json.h"
#include "lynxstack/trials/trial_summary.h"

namespace lynxstack::api {
namespace {

// The spread of a quantity over matches: the trials' own (trial_summary.h).
using Stat = trials::MeanStd;
using trials::Describe;

nlohmann::ordered_json StatJson(const Stat& s) {
  return {{"mean", s.mean}, {"std", s.std}, {"min", s.min}, {"median", s.median}, {"max", s.max}};
}

template <typename F>
Stat Over(const std::vector<match::MatchSummary>& m, F f) {
  std::vector<double> v;
  for (const auto& x : m) v.push_back(double(f(x)));
  return Describe(v);
}

template <typename F>
int Count(const std::vector<match::MatchSummary>& m, F f) {
  int n = 0;
  for (const auto& x : m) n += f(x) ? 1 : 0;
  return n;
}

template <typename F>
int Sum(const std::vector<match::MatchSummary>& m, F f) {
  int n = 0;
  for (const auto& x : m) n += f(x);
  return n;
}

// A failure's reason without its numbers ("the prediction moved 12.3 mm"
// and "... 8.1 mm" are one kind), prefixed by the skill.
std::string FailureKind(const control::SkillRecord& r) {
  std::string why;
  for (std::size_t i = 0; i < r.failure.size(); ++i) {
    const char c = r.failure[i];
    const bool digit = (c >= '0' && c <= '9') || (c == '.' && !why.empty() && why.back() == 'N');
    if (!digit)
      why += c;
    else if (why.empty() || why.back() != 'N')
      why += 'N';
  }
  return r.skill + ": " + why;
}

nlohmann::ordered_json TeamJson(const std::vector<match::MatchSummary>& m, bool red) {
  const auto T = [red](const match::MatchSummary& x) -> const match::TeamSummary& {
    return red ? x.red : x.blue;
  };
  nlohmann::ordered_json j;
  if (!m.empty() && T(m.front()).script) {  // a script team: how its runs ended
    std::map<std::string, int> exits;
    for (const auto& x : m) ++exits[T(x).script->exit];
    j["script"] = {{"path", T(m.front()).script->path},
                   {"exits", exits},
                   {"raised", Count(m, [&](auto& x) { return !T(x).script->error.empty(); })},
                   {"failed", Count(m, [&](auto& x) { return !T(x).script->failure.empty(); })},
                   {"malformed", Sum(m, [&](auto& x) { return T(x).script->malformed; })},
                   {"commands", StatJson(Over(m, [&](auto& x) { return T(x).script->commands; }))}};
  }
  j["score"] = StatJson(Over(m, [&](auto& x) { return T(x).score; }));
  j["blocks"] = StatJson(Over(m, [&](auto& x) { return T(x).blocks; }));
  j["static_blocks"] = StatJson(Over(m, [&](auto& x) { return T(x).static_blocks; }));
  j["dynamic_blocks"] = StatJson(Over(m, [&](auto& x) { return T(x).dynamic_blocks; }));
  j["white_up"] = StatJson(Over(m, [&](auto& x) { return T(x).white_up; }));
  // The report's stack height: the top face above the goal plate (the top
  // block's altitude + 10 mm; 0 without a block).
  j["stack_height_mm"] =
      StatJson(Over(m, [&](auto& x) { return T(x).blocks > 0 ? T(x).max_altitude_mm + 10 : 0; }));
  j["last_place_s"] = StatJson(Over(m, [&](auto& x) { return T(x).last_place_s; }));
  j["towers_standing"] = Count(m, [&](auto& x) { return T(x).tower_standing; });
  j["picks_attempted"] = Sum(m, [&](auto& x) { return T(x).stats.picks_attempted; });
  j["picks_succeeded"] = Sum(m, [&](auto& x) { return T(x).stats.picks_succeeded; });
  j["failed_picks"] = StatJson(Over(m, [&](auto& x) {
    return T(x).stats.picks_attempted - T(x).stats.picks_succeeded +
           T(x).stats.interceptions_attempted - T(x).stats.interceptions_succeeded;
  }));
  j["interceptions_attempted"] =
      Sum(m, [&](auto& x) { return T(x).stats.interceptions_attempted; });
  j["interceptions_closed"] = Sum(m, [&](auto& x) { return T(x).stats.interceptions_closed; });
  j["interceptions_succeeded"] =
      Sum(m, [&](auto& x) { return T(x).stats.interceptions_succeeded; });
  j["places_attempted"] = Sum(m, [&](auto& x) { return T(x).stats.places_attempted; });
  j["places_succeeded"] = Sum(m, [&](auto& x) { return T(x).stats.places_succeeded; });
  j["drops"] = Sum(m, [&](auto& x) { return T(x).stats.drops; });
  j["towers_toppled"] = Sum(m, [&](auto& x) { return T(x).stats.towers_toppled; });
  j["towers_started"] = Sum(m, [&](auto& x) { return T(x).stats.towers_started; });
  j["goal_picks"] = Sum(m, [&](auto& x) { return T(x).stats.goal_picks; });
  j["nudges_attempted"] = Sum(m, [&](auto& x) { return T(x).stats.nudges_attempted; });
  j["nudges_succeeded"] = Sum(m, [&](auto& x) { return T(x).stats.nudges_succeeded; });
  j["collisions_backed_off"] = Sum(m, [&](auto& x) { return T(x).stats.collisions; });
  j["skill_failures"] = Sum(m, [&](auto& x) { return T(x).stats.skill_failures; });
  j["safe_holds"] = Sum(m, [&](auto& x) { return T(x).stats.safe_holds; });
  j["commands_held_non_finite"] = Sum(m, [&](auto& x) { return T(x).guard.non_finite; });
  j["commands_held_out_of_limit"] = Sum(m, [&](auto& x) { return T(x).guard.out_of_limit; });
  j["stalls_over_5s"] = Count(m, [&](auto& x) { return T(x).stats.longest_stall_s > 5.0; });
  j["idle_over_5s"] = Count(m, [&](auto& x) { return T(x).longest_idle_s > 5.0; });
  // A stall to the end: still for over 5 s at the whistle with blocks left
  // on the own platforms (not a stall above: no skill came after it).
  j["stopped_with_blocks_left"] = Count(m, [&](auto& x) {
    return T(x).stats.trailing_stall_s > 5.0 && T(x).blocks_left_on_platforms > 0;
  });
  std::vector<double> plans;
  for (const auto& x : m) {
    for (double ms : T(x).stats.planner_solve_ms) plans.push_back(ms);
  }
  // Every failed skill by kind, most frequent first.
  std::map<std::string, int> kinds;
  for (const auto& x : m) {
    for (const control::SkillRecord& r : T(x).stats.skills) {
      if (!r.succeeded) ++kinds[FailureKind(r)];
    }
  }
  std::vector<std::pair<std::string, int>> sorted(kinds.begin(), kinds.end());
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](auto& a, auto& b) { return a.second > b.second; });
  nlohmann::ordered_json failures = nlohmann::ordered_json::object();
  for (const auto& [kind, n] : sorted) failures[kind] = n;
  j["failures_by_kind"] = failures;
  j["planner_solves"] = plans.size();
  j["planner_ms"] = StatJson(Describe(plans));
  // The solves by kind, pooled over the matches.
  std::map<std::string, control::SolveStatistics> kinds_pooled;
  for (const auto& x : m) {
    for (const auto& [kind, k] : T(x).stats.solves_by_kind) {
      control::SolveStatistics& p = kinds_pooled[kind];
      p.ms.insert(p.ms.end(), k.ms.begin(), k.ms.end());
      p.failures += k.failures;
    }
  }
  nlohmann::ordered_json by_kind = nlohmann::ordered_json::object();
  for (const auto& [kind, k] : kinds_pooled) by_kind[kind] = SolvesToJson(k);
  j["planner_by_kind"] = by_kind;
  // The policy's time a match (s) and its parts (match --json's
  // "controller"): the tracker's updates, the planners' solves, and the
  // rest of the policy's own Step (0 for a policy that does not time it).
  const auto total_s = [](const std::vector<double>& ms) { return 1e-3 * Total(ms); };
  j["controller_s"] = {
      {"total", StatJson(Over(m, [&](auto& x) { return T(x).controller_s; }))},
      {"estimator",
       StatJson(Over(m, [&](auto& x) { return total_s(T(x).stats.estimator_update_ms); }))},
      {"planners",
       StatJson(Over(m, [&](auto& x) { return total_s(T(x).stats.planner_solve_ms); }))},
      {"decisions", StatJson(Over(m, [&](auto& x) {
         const auto& st = T(x).stats;
         return st.step_ms.empty() ? 0.0
                                   : total_s(st.step_ms) - total_s(st.estimator_update_ms) -
                                         total_s(st.planner_solve_ms);
       }))}};
  return j;
}

}  // namespace

nlohmann::ordered_json BenchMatchToJson(const std::vector<match::MatchSummary>& m,
                                        const BenchMatchRequest& s) {
  const auto ratio = [](const match::MatchSummary& x) {
    return x.wall_time_s / *x.idle_wall_time_s;
  };
  nlohmann::ordered_json j;
  j["red"] = s.red;
  j["blue"] = s.blue;
  j["seeds"] = {s.first, s.last};
  j["matches"] = m.size();
  j["duration_s"] = s.duration_s;
  j["sensing"] = s.sensing;
  j["blocks"] = s.blocks;
  j["tracker_solve_every"] = s.tracker_solve_every;
  j["red_wins"] = Count(m, [](auto& x) { return x.winner == Winner::kRed; });
  j["blue_wins"] = Count(m, [](auto& x) { return x.winner == Winner::kBlue; });
  j["ties"] = Count(m, [](auto& x) { return x.winner == Winner::kTie; });
  j["arm_contacts"] = Sum(m, [](auto& x) { return x.arm_contacts; });
  j["blocks_out_of_play"] = Sum(m, [](auto& x) { return x.out_of_play; });
  j["wall_time_s"] = StatJson(Over(m, [](auto& x) { return x.wall_time_s; }));
  if (s.vs_idle) {
    j["idle_wall_time_s"] = StatJson(Over(m, [](auto& x) { return *x.idle_wall_time_s; }));
    j["wall_time_over_idle"] = StatJson(Over(m, ratio));
  }
  j["red_team"] = TeamJson(m, true);
  j["blue_team"] = TeamJson(m, false);
  if (s.per_match) {
    nlohmann::ordered_json rows = nlohmann::ordered_json::array();
    for (const auto& x : m) {
      rows.push_back({{"seed", x.seed},
                      {"red_score", x.red.score},
                      {"blue_score", x.blue.score},
                      {"red_blocks", x.red.blocks},
                      {"blue_blocks", x.blue.blocks},
                      {"red_tower_standing", x.red.tower_standing},
                      {"blue_tower_standing", x.blue.tower_standing},
                      {"winner", ToString(x.winner)},
                      {"wall_time_s", x.wall_time_s}});
      if (s.vs_idle) {
        rows.back()["idle_wall_time_s"] = *x.idle_wall_time_s;
        rows.back()["wall_time_over_idle"] = ratio(x);
      }
    }
    j["per_match"] = rows;
  }
  return j;
}

}  // namespace lynxstack::api
