#include "lynxstack/match/match_options.h"

#include <tuple>

#include "lynxstack/core/field_check.h"

namespace lynxstack::match {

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

}  // namespace lynxstack::match
