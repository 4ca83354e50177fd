// lynxstack sim: run the simulated course world with both arms holding their
// start pose; print the referee's result and the timing.

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "command.h"
#include "lynxstack/api/json.h"
#include "lynxstack/core/state_file.h"
#include "lynxstack/sim/course_sim.h"
#include "lynxstack/sim/recorders.h"
#include "score_report.h"

namespace lynxstack::app {

void RegisterSimCommand(CLI::App& app, Action& action) {
  CLI::App* cmd = app.add_subcommand(
      "sim",
      "Simulate the course world (Bullet) with both arms holding their start pose; "
      "print the referee's result and the timing");
  struct Flags {
    std::uint64_t seed = 1;
    double duration_s = 60.0;
    std::string sensing = "camera";
    std::string replay;
    std::string log;
    bool json = false;
  };
  auto flags = std::make_shared<Flags>();
  cmd->add_option("--seed", flags->seed, "world seed (blocks and sensing)")->capture_default_str();
  cmd->add_option("--duration", flags->duration_s, "simulated match time (s)")
      ->check(CLI::Range(0.02, 3600.0))
      ->capture_default_str();
  cmd->add_option("--sensing", flags->sensing,
                  "exact: the course's exact poses at 50 Hz; camera: 30 Hz, 50 ms latency, "
                  "1 mm and 1 degree noise, 2 % dropouts")
      ->check(CLI::IsMember({"exact", "camera"}))
      ->capture_default_str();
  cmd->add_option("--replay", flags->replay, "write a replay (JSON Lines, docs/REPLAY_FORMAT.md)");
  cmd->add_option("--log", flags->log,
                  "write red's sensing log (CSV t,name,x,y,z,qw,qx,qy,qz; 'lynxstack calibrate' "
                  "reads it)");
  cmd->add_flag("--json", flags->json, "print the result as JSON");
  cmd->callback([&action, flags] {
    sim::SimConfig config;
    config.seed = flags->seed;
    config.match_duration_s = flags->duration_s;
    config.sensing =
        flags->sensing == "exact" ? sim::SensingConfig::Exact() : sim::SensingConfig::Camera();
    std::string why;
    if (!config.IsValid(&why)) throw BadInput("sim: " + why);
    action = [flags, config] {
      const auto wall_start = std::chrono::steady_clock::now();
      sim::CourseSim world(config);
      std::optional<sim::ReplayWriter> replay;
      std::optional<sim::SensingLogWriter> log;
      if (!flags->replay.empty()) replay.emplace(flags->replay, world);
      if (!flags->log.empty()) log.emplace(flags->log, config);
      // The arms hold q = 0, gripper open, as set when the world was built.
      if (replay) replay->WriteFrame(world);
      while (!world.match_over()) {
        world.Step();
        const Observation red = world.Observe(Team::kRed);
        world.Observe(Team::kBlue);  // drained like a policy would
        if (log) log->Write(red.blocks);
        if (replay) replay->WriteFrame(world);
      }
      if (replay) replay->Finish(world);
      const double wall_s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
      const MatchScore score = world.Score();
      if (flags->json) {
        nlohmann::ordered_json out;
        out["seed"] = flags->seed;
        out["sim_time_s"] = world.time_s();
        out["wall_time_s"] = wall_s;
        out["real_time_factor"] = world.time_s() / wall_s;
        out["sensing"] = config.sensing.name;
        out["final_state"] =
            nlohmann::ordered_json::parse(StateToJson(world.TrueBlockStates(), LengthUnit::kMetre));
        out["score"] = api::MatchScoreToJson(score);
        std::cout << out.dump(2) << "\n";
      } else {
        char line[160];
        std::snprintf(line, sizeof line,
                      "seed %llu: %.2f s simulated in %.2f s of wall time (%.1fx real time, "
                      "settling included), sensing %s\n",
                      static_cast<unsigned long long>(flags->seed), world.time_s(), wall_s,
                      world.time_s() / wall_s, config.sensing.name.c_str());
        std::cout << line;
        for (const sim::SimEvent& e : world.events()) {
          std::cout << "  t=" << e.t_s << " " << sim::ToString(e.kind) << " " << e.arm << " "
                    << e.block << "\n";
        }
        std::cout << "\n";
        PrintScoreReport(score, std::cout);
      }
      return kExitOk;
    };
  });
}

}  // namespace lynxstack::app
