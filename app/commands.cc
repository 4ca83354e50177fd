#include <CLI/CLI.hpp>
#include <iostream>
#include <string>

#include "command.h"
#include "lynxstack/core/version.h"

namespace lynxstack::app {

void RegisterCommands(CLI::App& app, Action& action) {
  app.require_subcommand(1);
  RegisterKinCommand(app, action);
  RegisterScoreCommand(app, action);
  RegisterWorldCommand(app, action);
  RegisterMatchCommand(app, action);
  RegisterTrialsCommand(app, action);
  RegisterTournamentCommand(app, action);
  RegisterReplayCommand(app, action);
  RegisterSimCommand(app, action);
  RegisterCalibrateCommand(app, action);
  RegisterSynthlogCommand(app, action);
  RegisterBenchCommand(app, action);
}

int RunCommandLine(int argc, char** argv) {
  CLI::App app{
      "lynxstack: optimisation-driven control of a Lynx AL5D that picks blocks "
      "off a turning table and stacks them (MEAM 520 competition).",
      "lynxstack"};
  app.set_version_flag("--version", std::string("lynxstack ") + VersionString());
  Action action;
  RegisterCommands(app, action);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "lynxstack: " << e.what() << " (see 'lynxstack --help')\n";
    return kExitBadInput;
  } catch (const BadInput& e) {  // a flag's value, checked while parsing
    std::cerr << "lynxstack: " << e.what() << "\n";
    return kExitBadInput;
  }
  if (!action) return kExitBadInput;

  try {
    return action();
  } catch (const BadInput& e) {
    std::cerr << "lynxstack: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "lynxstack: error: " << e.what() << "\n";
    return kExitFailure;
  }
}

}  // namespace lynxstack::app
