// lynxstack score STATE.json: the course referee on a final state.

#include <CLI/CLI.hpp>
#include <iostream>
#include <string>

#include "command.h"
#include "lynxstack/api/json.h"
#include "lynxstack/core/referee.h"
#include "lynxstack/core/state_file.h"
#include "score_report.h"

namespace lynxstack::app {

void RegisterScoreCommand(CLI::App& app, Action& action) {
  CLI::App* cmd =
      app.add_subcommand("score",
                         "Score a final world state as the course referee did. STATE.json is "
                         "{\"units\": \"mm\"|\"m\", \"blocks\": [{\"name\": \"cube_static1\", "
                         "\"pose\": [[4x4 row-major world-frame transform]]}, ...]}");
  struct Flags {
    std::string path;
    bool json = false;
    std::string rule = "code";
  };
  auto flags = std::make_shared<Flags>();
  cmd->add_option("STATE", flags->path, "final state file (JSON)")->required();
  cmd->add_flag("--json", flags->json, "print the result as JSON");
  cmd->add_option("--rule", flags->rule,
                  "code: as the course's referee.py scored; supported: also require "
                  "each block to rest on the goal platform or a supported block")
      ->check(CLI::IsMember({"code", "supported"}))
      ->capture_default_str();
  cmd->callback([&action, flags] {
    action = [flags] {
      std::vector<BlockState> blocks;
      try {
        blocks = ReadStateFile(flags->path);
      } catch (const StateFileError& e) {
        throw BadInput(std::string("score: ") + e.what());
      }
      RefereeOptions options;
      options.rule = flags->rule == "supported" ? ScoringRule::kSupported : ScoringRule::kCode;
      const MatchScore match = ScoreMatch(blocks, options);
      if (flags->json) {
        std::cout << api::MatchScoreToJson(match).dump(2) << "\n";
      } else {
        PrintScoreReport(match, std::cout);
      }
      return kExitOk;
    };
  });
}

}  // namespace lynxstack::app
