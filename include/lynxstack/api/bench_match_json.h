#pragma once

// Many seeded matches and what they add up to, as JSON: what `lynxstack
// bench match --json` prints and lynxstack.bench_match() returns. Every
// quantity over the matches with its spread (mean, std, min, median, max),
// every failure mode counted, the planners' and controllers' times.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "lynxstack/api/match_request.h"
#include "lynxstack/match/match_series.h"

namespace lynxstack::api {

nlohmann::ordered_json BenchMatchToJson(const std::vector<match::MatchSummary>& matches,
                                        const BenchMatchRequest& request);

}  // namespace lynxstack::api
