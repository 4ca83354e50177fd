#pragma once

// The contract between main() and the subcommands.

#include <functional>
#include <stdexcept>

namespace CLI {
class App;
}

namespace lynxstack::app {

// Bad usage or bad input (a file, a value): exit code 2.
class BadInput : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Exit codes of every subcommand.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitBadInput = 2;

// A subcommand registers itself on the parent app and stores the action to
// run once parsing has succeeded. The action returns an exit code and may
// throw BadInput (2) or any other std::exception (1).
using Action = std::function<int()>;

void RegisterKinCommand(CLI::App& app, Action& action);
void RegisterScoreCommand(CLI::App& app, Action& action);
void RegisterWorldCommand(CLI::App& app, Action& action);
void RegisterSimCommand(CLI::App& app, Action& action);
void RegisterCalibrateCommand(CLI::App& app, Action& action);
void RegisterSynthlogCommand(CLI::App& app, Action& action);
void RegisterBenchCommand(CLI::App& app, Action& action);
void RegisterMatchCommand(CLI::App& app, Action& action);
void RegisterTrialsCommand(CLI::App& app, Action& action);
void RegisterReplayCommand(CLI::App& app, Action& action);
// Under `bench`.
void RegisterBenchMatchCommand(CLI::App& bench, Action& action);

}  // namespace lynxstack::app
