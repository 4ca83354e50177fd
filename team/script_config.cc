#include "lynxstack/team/script_config.h"

#include "lynxstack/core/field_check.h"

namespace lynxstack::team {

const char* ToString(Clock clock) { return clock == Clock::kLockstep ? "lockstep" : "realtime"; }

bool ParseClock(const std::string& text, Clock* clock) {
  for (Clock c : {Clock::kLockstep, Clock::kRealtime}) {
    if (text == ToString(c)) {
      *clock = c;
      return true;
    }
  }
  return false;
}

bool ScriptConfig::IsValid(std::string* why) const {
  FieldCheck check(why);
  check.Greater("connect_timeout_s", connect_timeout_s, 0.0)
      .AtMost("connect_timeout_s", connect_timeout_s, 600.0)
      .Greater("reply_timeout_s", reply_timeout_s, 0.0)
      .AtMost("reply_timeout_s", reply_timeout_s, 600.0)
      .That(external || !path.empty(), "path: empty")
      .That(!log_path.empty(), "log_path: empty")
      .That(compat.empty() || compat == "2020", "compat: not empty or \"2020\"");
  return check.ok();
}

}  // namespace lynxstack::team
