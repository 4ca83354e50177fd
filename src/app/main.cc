// lynxstack: optimisation-driven control for the MEAM 520 pick-and-stack
// competition. Exceptions are caught only here.

#include <CLI/CLI.hpp>
#include <iostream>
#include <string>

#include "command.h"
#include "lynxstack/core/version.h"

int main(int argc, char** argv) {
  using namespace lynxstack::app;
  CLI::App app{
      "lynxstack: optimisation-driven control of a Lynx AL5D that picks blocks "
      "off a turning table and stacks them (MEAM 520 competition).",
      "lynxstack"};
  app.set_version_flag("--version", std::string("lynxstack ") + lynxstack::VersionString());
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

  try {
    return action ? action() : kExitBadInput;
  } catch (const BadInput& e) {
    std::cerr << "lynxstack: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "lynxstack: error: " << e.what() << "\n";
    return kExitFailure;
  }
}
