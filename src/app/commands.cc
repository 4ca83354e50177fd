#include <CLI/CLI.hpp>

#include "command.h"

namespace lynxstack::app {

void RegisterCommands(CLI::App& app, Action& action) {
  app.require_subcommand(1);
  RegisterKinCommand(app, action);
  RegisterScoreCommand(app, action);
  RegisterWorldCommand(app, action);
  RegisterMatchCommand(app, action);
  RegisterTrialsCommand(app, action);
  RegisterReplayCommand(app, action);
  RegisterSimCommand(app, action);
  RegisterCalibrateCommand(app, action);
  RegisterSynthlogCommand(app, action);
  RegisterBenchCommand(app, action);
}

}  // namespace lynxstack::app
