// lynxstack world: randomise the course world as the course's block
// randomiser did, print it, optionally write it and score it.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <string>

#include "command.h"
#include "lynxstack/api/json.h"
#include "lynxstack/core/block_randomizer.h"
#include "lynxstack/core/cube_grasps.h"
#include "lynxstack/core/referee.h"
#include "lynxstack/core/state_file.h"
#include "score_report.h"

namespace lynxstack::app {

void RegisterWorldCommand(CLI::App& app, Action& action) {
  CLI::App* cmd =
      app.add_subcommand("world",
                         "Randomise the 13 blocks with the course's distribution (seeded) and "
                         "print the layout; --resting places each block at its ideal rest pose on "
                         "the support below it (no physics), --out writes a state file that "
                         "'lynxstack score' reads, --score scores it");
  struct Flags {
    std::uint64_t seed = 1;
    bool resting = false;
    std::string out;
    std::string units = "m";
    bool score = false;
    bool json = false;
  };
  auto flags = std::make_shared<Flags>();
  cmd->add_option("--seed", flags->seed, "random seed")->capture_default_str();
  cmd->add_flag("--resting", flags->resting,
                "ideal rest poses instead of the spawn poses at z = 70 mm");
  cmd->add_option("--out", flags->out, "write the state to this JSON file");
  cmd->add_option("--units", flags->units, "units of the written file")
      ->check(CLI::IsMember({"m", "mm"}))
      ->capture_default_str();
  cmd->add_flag("--score", flags->score, "also score the layout with the course referee");
  cmd->add_flag("--json", flags->json, "print the state (and score) as JSON");
  cmd->callback([&action, flags] {
    action = [flags] {
      std::vector<BlockState> blocks = RandomizeBlocks(flags->seed);
      if (flags->resting) blocks = IdealRestingLayout(blocks);
      const LengthUnit unit = flags->units == "mm" ? LengthUnit::kMillimetre : LengthUnit::kMetre;
      if (!flags->out.empty()) WriteStateFile(flags->out, blocks, unit);
      const MatchScore match = ScoreMatch(blocks);
      if (flags->json) {
        nlohmann::ordered_json out = nlohmann::ordered_json::parse(StateToJson(blocks, unit));
        out["seed"] = flags->seed;
        if (flags->score) out["score"] = api::MatchScoreToJson(match);
        std::cout << out.dump(2) << "\n";
        return kExitOk;
      }
      std::cout << "seed " << flags->seed << ", "
                << (flags->resting ? "ideal resting poses" : "spawn poses")
                << " (world frame, mm)\n";
      // Which arm could grasp each block where it is (top and side grasps of
      // lynxstack::FeasibleCubeGrasps, from each base frame).
      const LynxModel model = LynxModel::Al5d();
      const auto reach = [&model](const BlockState& b, Team team) -> std::string {
        bool top = false, side = false;
        for (const CubeGrasp& g : FeasibleCubeGrasps(model, X_WBase(team).inverse() * b.X_WB)) {
          (g.kind == GraspKind::kTop ? top : side) = true;
        }
        return top && side ? "top+side" : top ? "top" : side ? "side" : "-";
      };
      std::cout << "name            kind     owner      x        y        z     white up  "
                   "red can grasp  blue can grasp\n";
      for (const BlockState& b : blocks) {
        const BlockIdentity id = *ParseBlockName(b.name);
        const Eigen::Vector3d p = b.X_WB.translation() * 1e3;
        char line[160];
        std::snprintf(line, sizeof line, "%-15s %-8s %-6s %8.1f %8.1f %8.1f   %-8s  %-13s  %s\n",
                      b.name.c_str(), ToString(id.kind), id.owner ? ToString(*id.owner) : "-",
                      p.x(), p.y(), p.z(), b.X_WB.linear()(2, 2) > 0.9 ? "yes" : "no",
                      reach(b, Team::kRed).c_str(), reach(b, Team::kBlue).c_str());
        std::cout << line;
      }
      if (!flags->out.empty()) std::cout << "wrote " << flags->out << "\n";
      if (flags->score) {
        std::cout << "\n";
        PrintScoreReport(match, std::cout);
      }
      return kExitOk;
    };
  });
}

}  // namespace lynxstack::app
