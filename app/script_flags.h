#pragma once

// The flags of every command that can play a team script (match, bench
// match, trials): --clock, --python, --script-timeout (api/team_policy.h
// reads them).

#include <memory>
#include <string>

#include "lynxstack/api/team_policy.h"

namespace CLI {
class App;
}

namespace lynxstack::app {

// Registers the three flags on `cmd`, with `default_clock` for --clock.
void AddScriptFlags(CLI::App* cmd, api::ScriptSettings* flags, const std::string& default_clock);

}  // namespace lynxstack::app
