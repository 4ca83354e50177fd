// The command line of every subcommand, as main() parses it: the input is
// the arguments, one per line (at most 64). Parsing either succeeds, with
// an action set and every flag's value checked, or throws CLI11's ParseError
// (help and version among them) or BadInput. Nothing runs: actions read
// files and play matches, and their inputs have fuzz targets of their own.

#include <CLI/CLI.hpp>
#include <vector>

#include "command.h"
#include "fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace lynxstack;
  std::vector<std::string> args = {"lynxstack"};
  std::string arg;
  for (std::size_t i = 0; i < size && args.size() <= 64; ++i) {
    const char c = char(data[i]);
    if (c == '\n') {
      args.push_back(arg);
      arg.clear();
    } else {
      arg += c;
    }
  }
  if (!arg.empty() && args.size() <= 64) args.push_back(arg);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  CLI::App app{"lynxstack", "lynxstack"};
  app.set_version_flag("--version", "lynxstack fuzz");
  app::Action action;
  app::RegisterCommands(app, action);
  try {
    app.parse(int(argv.size()), argv.data());
  } catch (const CLI::ParseError&) {
    return 0;
  } catch (const app::BadInput&) {
    return 0;
  }
  fuzz::Check(bool(action), "parsed, but no action set");
  return 0;
}
