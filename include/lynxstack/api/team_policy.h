#pragma once

// A team's policy by name, as every entry point that plays one takes it
// (match, bench match, trials, the Python package): a built-in's name,
// "script:PATH" or "external", and how a script team plays (its clock, its
// interpreter, how long it may keep the match waiting).

#include <string>

#include "lynxstack/api/bad_request.h"
#include "lynxstack/match/policy_factory.h"
#include "lynxstack/team/script_config.h"

namespace lynxstack::api {

struct ScriptSettings {
  std::string clock;     // lockstep or realtime: set by the caller's default
  std::string python{};  // empty: team::DefaultPython()
  std::string compat{};  // "2020" or empty (team::ScriptConfig::compat)
  double timeout_s = 5.0;
  double log_mb = 10.0;       // team::ScriptConfig::log_mb
  double memory_mb = 4096.0;  // team::ScriptConfig::memory_mb
};

// The clock named in `settings` (lockstep unless it names realtime).
team::Clock ClockOf(const ScriptSettings& settings);

// The interpreter `settings` names (as given, once ResolveExecutable finds
// it), or team::DefaultPython() when it names none. Throws BadRequest
// starting with `flag` ("--python: no executable 'X'") when there is no
// such executable.
std::string InterpreterOf(const std::string& flag, const ScriptSettings& settings);

// BadRequest naming the command's flag for a clock that is not lockstep or
// realtime, or a timeout out of [0.05, 600] s (what the command's parser
// checks, for callers without it).
void CheckScriptSettings(const ScriptSettings& settings);

// Parses a team's policy name (`flag` names it in the error) into *kind
// and, for "script:PATH" or "external", options->script, its log at
// `log_base`.COLOUR.log. Throws BadRequest with one line if it is not one.
void ParseTeamPolicy(const std::string& flag, const std::string& text, Team team,
                     const std::string& log_base, const ScriptSettings& settings,
                     control::PolicyKind* kind, match::PolicyOptions* options);

// Where a script team's log goes: beside the replay (its path without the
// extension), else the script's file name without its extension, in the
// working directory.
std::string ScriptLogBase(const std::string& replay_path, const std::string& policy_text);

}  // namespace lynxstack::api
