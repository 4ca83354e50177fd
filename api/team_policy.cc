#include "lynxstack/api/team_policy.h"

#include <algorithm>
#include <cstdio>

#include "lynxstack/team/script_process.h"

namespace lynxstack::api {
namespace {

// How long an external script (started by hand, perhaps stopped at a
// breakpoint) is waited for, at least.
constexpr double kExternalTimeoutS = 600.0;

// The path without the extension of its file name ("a/b.c" -> "a/b").
std::string WithoutExtension(const std::string& path) {
  const std::size_t slash = path.rfind('/');
  const std::size_t dot = path.rfind('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash) ||
      dot == (slash == std::string::npos ? 0 : slash + 1)) {
    return path;
  }
  return path.substr(0, dot);
}

std::string Number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", x);
  return text;
}

}  // namespace

team::Clock ClockOf(const ScriptSettings& flags) {
  team::Clock clock = team::Clock::kLockstep;
  team::ParseClock(flags.clock, &clock);
  return clock;
}

std::string InterpreterOf(const std::string& flag, const ScriptSettings& settings) {
  if (settings.python.empty()) {
    const std::string python = team::DefaultPython();
    if (python.empty()) {
      throw BadRequest(flag +
                       ": no /usr/bin/python3 and no python3 on PATH (name one with --python)");
    }
    return python;
  }
  if (team::ResolveExecutable(settings.python).empty()) {
    throw BadRequest(flag + ": no executable '" + settings.python + "'");
  }
  return settings.python;
}

std::string ScriptLogBase(const std::string& replay_path, const std::string& policy_text) {
  if (!replay_path.empty()) return WithoutExtension(replay_path);
  if (policy_text == "external") return "external";
  const std::string path = policy_text.substr(policy_text.find(':') + 1);
  const std::size_t slash = path.rfind('/');
  return WithoutExtension(slash == std::string::npos ? path : path.substr(slash + 1));
}

void CheckScriptSettings(const ScriptSettings& s) {
  if (s.clock != "lockstep" && s.clock != "realtime") {
    throw BadRequest("--clock: not lockstep or realtime: '" + s.clock + "'");
  }
  if (!s.compat.empty() && s.compat != "2020") {
    throw BadRequest("--compat: not 2020: '" + s.compat + "'");
  }
  if (!(s.log_mb >= 0.0 && s.log_mb <= 1e6)) {
    throw BadRequest("--script-log-mb: " + Number(s.log_mb) + " is not in [0, 1e6]");
  }
  if (!(s.memory_mb == 0.0 || (s.memory_mb >= team::kMinScriptMemoryMb && s.memory_mb <= 1e7))) {
    throw BadRequest("--script-memory-mb: " + Number(s.memory_mb) + " is not 0 or in [" +
                     Number(team::kMinScriptMemoryMb) +
                     ", 1e7] (Python with numpy takes about 80 MB of address space)");
  }
  if (!(s.timeout_s >= 0.05 && s.timeout_s <= 600.0)) {
    throw BadRequest("--script-timeout: " + Number(s.timeout_s) + " s is not in [0.05, 600]");
  }
}

void ParseTeamPolicy(const std::string& flag, const std::string& text, Team team,
                     const std::string& log_base, const ScriptSettings& flags,
                     control::PolicyKind* kind, match::PolicyOptions* options) {
  std::string path, why;
  team::ScriptConfig& s = options->script;
  if (text == "external") {  // a script started by hand, waited for as long as a person needs
    CheckScriptSettings(flags);
    *kind = control::PolicyKind::kScript;
    s.external = true;
    s.clock = ClockOf(flags);
    s.compat = flags.compat;
    s.reply_timeout_s = s.connect_timeout_s = std::max(flags.timeout_s, kExternalTimeoutS);
    s.log_path = log_base + (team == Team::kRed ? ".red.log" : ".blue.log");
    return;
  }
  if (!match::ParsePolicyName(text, kind, &path, &why)) throw BadRequest(flag + ": " + why);
  if (*kind != control::PolicyKind::kScript) return;
  CheckScriptSettings(flags);
  s.path = path;
  s.python = InterpreterOf("--python", flags);
  s.compat = flags.compat;
  s.log_mb = flags.log_mb;
  s.memory_mb = flags.memory_mb;
  s.clock = ClockOf(flags);
  s.reply_timeout_s = flags.timeout_s;
  s.connect_timeout_s = flags.timeout_s;
  s.log_path = log_base + (team == Team::kRed ? ".red.log" : ".blue.log");
}

}  // namespace lynxstack::api
