#pragma once

// The contract between main() and the subcommands.

#include <functional>

#include "lynxstack/api/bad_request.h"

namespace CLI {
class App;
}

namespace lynxstack::app {

// Bad usage or bad input (a file, a value): exit code 2.
using BadInput = api::BadRequest;

// Exit codes of every subcommand.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitBadInput = 2;

// A subcommand registers itself on the parent app and stores the action to
// run once parsing has succeeded. Every flag's value is checked while
// parsing (CLI11's checks, then the subcommand's callback, which throws
// BadInput), before anything runs; the action itself reads files and does
// the work. It returns an exit code and may throw BadInput (2, a file's
// content) or any other std::exception (1).
using Action = std::function<int()>;

// Every subcommand on `app` (which then requires one): what main() parses,
// and what the command-line fuzz target parses.
void RegisterCommands(CLI::App& app, Action& action);

// `lynxstack ARGV...`: parses, then runs the command's action, and returns
// the exit code. Help and --version go to std::cout, every failure to
// std::cerr as one line "lynxstack: ...". Exceptions end here.
int RunCommandLine(int argc, char** argv);

void RegisterKinCommand(CLI::App& app, Action& action);
void RegisterScoreCommand(CLI::App& app, Action& action);
void RegisterWorldCommand(CLI::App& app, Action& action);
void RegisterSimCommand(CLI::App& app, Action& action);
void RegisterCalibrateCommand(CLI::App& app, Action& action);
void RegisterSynthlogCommand(CLI::App& app, Action& action);
void RegisterBenchCommand(CLI::App& app, Action& action);
void RegisterMatchCommand(CLI::App& app, Action& action);
void RegisterTrialsCommand(CLI::App& app, Action& action);
void RegisterTournamentCommand(CLI::App& app, Action& action);
void RegisterReplayCommand(CLI::App& app, Action& action);
// Under `bench`.
void RegisterBenchMatchCommand(CLI::App& bench, Action& action);
void RegisterBenchForecastCommand(CLI::App& bench, Action& action);

}  // namespace lynxstack::app
