#pragma once

// A match's result as JSON: what `lynxstack match --json` prints and
// lynxstack.match() returns.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "lynxstack/match/match.h"

namespace lynxstack::api {

// Solves of one kind: {"solves", "failures", "median_ms", "p90_ms",
// "p99_ms", "max_ms", "total_ms"} (match --json's planner.by_kind, bench
// match's planner_by_kind pooled over its matches).
nlohmann::ordered_json SolvesToJson(const control::SolveStatistics& solves);

// What the result's header repeats of the match's settings.
struct MatchJsonSettings {
  std::uint64_t seed = 1;
  double duration_s = 60.0;
  std::string sensing, fault = "none";
  team::Clock clock = team::Clock::kLockstep;
};

// {"seed", "duration_s", "sensing", "fault", "red": {...}, "blue": {...},
//  "winner", "tiebreak", "wall_time_s", "clock"[, "realtime_max_late_ms"]}
nlohmann::ordered_json MatchResultToJson(const match::MatchResult& r,
                                         const MatchJsonSettings& settings);

}  // namespace lynxstack::api
