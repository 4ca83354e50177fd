// lynxstack synthlog: write a synthetic sensing log with known truth (blocks
// riding an ideal turntable, Gaussian noise, optional gross outliers and a
// block lifted off part-way), for trying `lynxstack calibrate`.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "command.h"
#include "lynxstack/core/random_stream.h"
#include "lynxstack/estimators/synthetic_log.h"
#include "lynxstack/sim/recorders.h"

namespace lynxstack::app {

void RegisterSynthlogCommand(CLI::App& app, Action& action) {
  CLI::App* cmd = app.add_subcommand(
      "synthlog", "Write a synthetic sensing log with known truth (in its comment lines)");
  struct Flags {
    std::string out;
    std::uint64_t seed = 1;
    double omega = 0.5;
    double cx = 0.0, cy = 0.0;
    int blocks = 5;
    double duration = 10.0;
    double rate = 30.0;
    double sigma_pos = 0.001;
    double sigma_yaw_deg = 1.0;
    double outliers = 0.0;
    double remove_at = -1.0;
  };
  auto f = std::make_shared<Flags>();
  cmd->add_option("--out", f->out, "log file to write (CSV)")->required();
  cmd->add_option("--seed", f->seed, "seed of the radii, phases and noise")->capture_default_str();
  cmd->add_option("--omega", f->omega, "true rate (rad/s)")
      ->check(CLI::Range(-10.0, 10.0))
      ->capture_default_str();
  cmd->add_option("--cx", f->cx, "true centre x (m)")
      ->check(CLI::Range(-1.0, 1.0))
      ->capture_default_str();
  cmd->add_option("--cy", f->cy, "true centre y (m)")
      ->check(CLI::Range(-1.0, 1.0))
      ->capture_default_str();
  cmd->add_option("--blocks", f->blocks, "blocks on the table")
      ->check(CLI::Range(1, 5))
      ->capture_default_str();
  cmd->add_option("--duration", f->duration, "seconds")
      ->check(CLI::Range(0.01, 3600.0))
      ->capture_default_str();
  cmd->add_option("--rate", f->rate, "frames per second")
      ->check(CLI::Range(0.1, 1000.0))
      ->capture_default_str();
  cmd->add_option("--sigma-pos", f->sigma_pos, "position noise per axis (m)")
      ->check(CLI::Range(0.0, 0.1))
      ->capture_default_str();
  cmd->add_option("--sigma-yaw-deg", f->sigma_yaw_deg, "yaw noise (degrees)")
      ->check(CLI::Range(0.0, 45.0))
      ->capture_default_str();
  cmd->add_option("--outliers", f->outliers, "share of samples moved 5 cm")
      ->check(CLI::Range(0.0, 0.9))
      ->capture_default_str();
  cmd->add_option("--remove-block-at", f->remove_at, "lift the first block off at this time (s)");
  cmd->callback([&action, f] {
    action = [f] {
      estimators::SyntheticLogSpec spec;
      RandomStream rng(f->seed);
      spec.truth.omega_rad_per_s = f->omega;
      spec.truth.center_m = {f->cx, f->cy};
      spec.truth.height_m = 0.06;
      for (int i = 0; i < f->blocks; ++i) {
        spec.truth.tracks.push_back({BlockName(BlockKind::kDynamic, i + 1),
                                     rng.Uniform(0.01, 0.085), rng.Uniform(-M_PI, M_PI),
                                     rng.Uniform(0.0, M_PI / 2)});
      }
      spec.duration_s = f->duration;
      spec.rate_hz = f->rate;
      spec.position_sigma_m = f->sigma_pos;
      spec.yaw_sigma_rad = f->sigma_yaw_deg * M_PI / 180.0;
      spec.outlier_fraction = f->outliers;
      if (f->remove_at >= 0) {
        spec.removed_track = 0;
        spec.removal_time_s = f->remove_at;
      }
      const estimators::SyntheticLog log =
          estimators::MakeSyntheticLog(spec, rng.UniformIndex(1ull << 62));
      std::vector<std::string> comments = {"lynxstack synthetic sensing log (lynxstack synthlog)",
                                           "seed=" + std::to_string(f->seed)};
      char line[256];
      std::snprintf(line, sizeof line, "true_turntable_rate_rad_per_s=%.17g", f->omega);
      comments.push_back(line);
      std::snprintf(line, sizeof line, "true_turntable_center_m=%.17g,%.17g", f->cx, f->cy);
      comments.push_back(line);
      std::snprintf(line, sizeof line, "sigma_pos_m=%.9g sigma_yaw_deg=%.9g outlier_fraction=%.9g",
                    f->sigma_pos, f->sigma_yaw_deg, f->outliers);
      comments.push_back(line);
      for (const auto& t : spec.truth.tracks) {
        std::snprintf(line, sizeof line, "true_track %s radius_m=%.9g phase_at_t0_rad=%.9g",
                      t.name.c_str(), t.radius_m, t.phase_rad);
        comments.push_back(line);
      }
      if (f->remove_at >= 0) {
        std::snprintf(line, sizeof line, "true_removal %s at_s=%.9g",
                      spec.truth.tracks[0].name.c_str(), f->remove_at);
        comments.push_back(line);
      }
      sim::SensingLogWriter writer(f->out, comments);
      writer.Write(log.samples);
      std::cout << "wrote " << log.samples.size() << " samples to " << f->out << "\n";
      return kExitOk;
    };
  });
}

}  // namespace lynxstack::app
