#include "lynxstack/match/match.h"

#include <algorithm>
#include <chrono>
#include <optional>
#include <stdexcept>

#include "lynxstack/core/stop_request.h"
#include "lynxstack/match/match_session.h"
#include "lynxstack/team/script_policy.h"

namespace lynxstack::match {

MatchResult PlayMatch(const MatchOptions& options) {
  if (options.red == PolicyKind::kCommanded || options.blue == PolicyKind::kCommanded) {
    throw std::invalid_argument("invalid match options: a commanded team plays in a MatchSession");
  }
  MatchSession session({options, false});
  const std::vector<team::ScriptPolicy*>& scripts = session.scripts();
  // Only a script can tell the clocks apart: built-in policies run as fast as they go.
  const bool realtime = options.clock == team::Clock::kRealtime && !scripts.empty();
  if (realtime) {  // the start signal, when every script is ready for it
    while (!std::all_of(scripts.begin(), scripts.end(), [](auto* s) { return s->ready(); })) {
      ThrowIfStopRequested();
      team::ServeScriptsUntil(scripts, team::WallClock::now() + std::chrono::milliseconds(5));
    }
  }
  const auto clock_start = team::WallClock::now();
  double realtime_max_late_s = 0.0;
  std::string why;
  while (!session.over()) {
    if (realtime) {
      const auto due = clock_start + std::chrono::duration_cast<team::WallClock::duration>(
                                         std::chrono::duration<double>(session.time_s()));
      team::ServeScriptsUntil(scripts, due);
      // A tick that starts late delays the commands that came before it.
      const double late_s = std::chrono::duration<double>(team::WallClock::now() - due).count();
      realtime_max_late_s = std::max(realtime_max_late_s, late_s);
    }
    ThrowIfStopRequested();
    session.Step(std::nullopt, std::nullopt, &why);
  }
  MatchResult result = session.Finish();
  if (realtime) result.realtime_max_late_s = realtime_max_late_s;
  return result;
}

}  // namespace lynxstack::match
