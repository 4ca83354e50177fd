#include "lynxstack/control/match.h"

#include <algorithm>
#include <chrono>
#include <optional>
#include <stdexcept>
#include <tuple>

#include "lynxstack/control/match_session.h"
#include "lynxstack/control/script_policy.h"
#include "lynxstack/core/field_check.h"
#include "lynxstack/core/stop_request.h"

namespace lynxstack::control {

bool MatchOptions::IsValid(std::string* why) const {
  std::string sensing_why, turntable_why, knock_why;
  const bool sensing_ok = sensing.IsValid(&sensing_why);
  const bool turntable_ok = turntable.IsValid(&turntable_why);
  const bool knock_ok = knock.IsValid(&knock_why);
  FieldCheck check(why);
  check.Greater("duration_s", duration_s, 0.0)
      .AtMost("duration_s", duration_s, 3600.0)
      .Nested("sensing", sensing_ok, sensing_why)
      .Nested("turntable", turntable_ok, turntable_why)
      .Nested("knock", knock_ok, knock_why)
      .AtLeast("red_options.tracker_solve_every", red_options.tracker_solve_every, 1)
      .AtLeast("blue_options.tracker_solve_every", blue_options.tracker_solve_every, 1);
  for (const auto& [name, kind, policy] : {std::tuple{"red_options.script", red, &red_options},
                                           {"blue_options.script", blue, &blue_options}}) {
    if (kind != PolicyKind::kScript) continue;
    std::string script_why;
    const bool script_ok = policy->script.IsValid(&script_why);
    check.Nested(name, script_ok, script_why);
  }
  return check.ok();
}

MatchResult PlayMatch(const MatchOptions& options) {
  if (options.red == PolicyKind::kCommanded || options.blue == PolicyKind::kCommanded) {
    throw std::invalid_argument("invalid match options: a commanded team plays in a MatchSession");
  }
  MatchSession session({options, false});
  const std::vector<ScriptPolicy*>& scripts = session.scripts();
  // Only a script can tell the clocks apart: built-in policies run as fast as they go.
  const bool realtime = options.clock == team::Clock::kRealtime && !scripts.empty();
  if (realtime) {  // the start signal, when every script is ready for it
    while (!std::all_of(scripts.begin(), scripts.end(), [](auto* s) { return s->ready(); })) {
      ThrowIfStopRequested();
      ServeScriptsUntil(scripts, team::WallClock::now() + std::chrono::milliseconds(5));
    }
  }
  const auto clock_start = team::WallClock::now();
  double realtime_max_late_s = 0.0;
  std::string why;
  while (!session.over()) {
    if (realtime) {
      const auto due = clock_start + std::chrono::duration_cast<team::WallClock::duration>(
                                         std::chrono::duration<double>(session.time_s()));
      ServeScriptsUntil(scripts, due);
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

}  // namespace lynxstack::control
