// lynxstack replay FILE --html OUT.html: one self-contained page that
// plays a recorded match in 3D (api/replay_page.h).

#include <CLI/CLI.hpp>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>

#include "command.h"
#include "lynxstack/api/replay_page.h"

namespace lynxstack::app {

void RegisterReplayCommand(CLI::App& app, Action& action) {
  CLI::App* cmd = app.add_subcommand(
      "replay",
      "Write a recorded match (lynxstack match --replay FILE) as one HTML page that plays it in "
      "3D: both arms, the blocks with their white faces, the turntable and platforms; play, "
      "pause, speed, a timeline of the events; each controller's rate estimate and planned grasp");
  struct Flags {
    std::string in, html;
    double fps = 25.0;
  };
  auto f = std::make_shared<Flags>();
  cmd->add_option("FILE", f->in, "the replay (JSON Lines)")->required();
  cmd->add_option("--html", f->html, "the page to write")->required();
  cmd->add_option("--fps", f->fps, "frames a second kept in the page")
      ->check(CLI::Range(1.0, 100.0))
      ->capture_default_str();
  cmd->callback([&action, f] {
    action = [f] {
      const std::string page = api::ReplayPage(api::PackReplay(f->in, f->fps));
      std::ofstream out(f->html, std::ios::binary);
      if (!out) throw std::runtime_error(f->html + ": cannot be written");
      out << page;
      out.close();
      if (!out) throw std::runtime_error(f->html + ": write failed");
      std::cout << f->html << ": " << page.size() / 1024 << " KiB\n";
      return kExitOk;
    };
  });
}

}  // namespace lynxstack::app
