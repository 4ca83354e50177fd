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
      .That(compat.empty() || compat == "2020", "compat: not empty or \"2020\"")
      .AtLeast("log_mb", log_mb, 0.0)
      .AtMost("log_mb", log_mb, 1e6)
      .That(memory_mb == 0.0 || memory_mb >= kMinScriptMemoryMb,
            "memory_mb: under " + std::to_string(int(kMinScriptMemoryMb)) +
                " MB (a python with numpy needs about that; 0 for no cap)")
      .AtMost("memory_mb", memory_mb, 1e7);
  return check.ok();
}

}  // namespace lynxstack::team
