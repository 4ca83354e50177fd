#pragma once

// The flags of every command that can play a team script (match, bench
// match, trials): --clock, --python, --script-timeout, and the policy names
// with "script:PATH" among them.

#include <memory>
#include <string>

#include "lynxstack/match/policy_factory.h"
#include "lynxstack/team/script_config.h"

namespace CLI {
class App;
}

namespace lynxstack::app {

struct ScriptFlags {
  std::string clock;  // set by the caller's default
  std::string python = "python3";
  double timeout_s = 5.0;
};

// Registers the three flags on `cmd`, with `default_clock` for --clock.
void AddScriptFlags(CLI::App* cmd, ScriptFlags* flags, const std::string& default_clock);

// The clock named by --clock (checked while parsing).
team::Clock ClockOf(const ScriptFlags& flags);

// Parses a team's policy name (`flag` names it in the error) into *kind
// and, for "script:PATH", options->script, its log at
// `log_base`.COLOUR.log. Throws BadInput with one line if it is not one.
void ParseTeamPolicy(const std::string& flag, const std::string& text, Team team,
                     const std::string& log_base, const ScriptFlags& flags,
                     control::PolicyKind* kind, match::PolicyOptions* options);

// Where a script team's log goes: beside the replay (its path without the
// extension), else the script's file name without its extension, in the
// working directory.
std::string ScriptLogBase(const std::string& replay_path, const std::string& policy_text);

}  // namespace lynxstack::app
