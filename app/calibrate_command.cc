// lynxstack calibrate LOG.csv: fit the turntable's rate and centre from a
// recorded sensing log.

#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "command.h"
#include "lynxstack/api/calibrate.h"
#include "lynxstack/estimators/sensing_log.h"
#include "lynxstack/estimators/turntable_fit.h"

namespace lynxstack::app {
namespace {

// "X,Y" -> two finite numbers, or throws BadInput.
Eigen::Vector2d ParsePair(const std::string& text, const char* flag) {
  std::istringstream in(text);
  double x = 0, y = 0;
  char comma = 0;
  std::string rest;
  if (!(in >> x >> comma >> y) || comma != ',' || (in >> rest) || !std::isfinite(x) ||
      !std::isfinite(y)) {
    throw BadInput(std::string("calibrate: ") + flag + ": expected two numbers 'X,Y', got '" +
                   text + "'");
  }
  return {x, y};
}

}  // namespace

void RegisterCalibrateCommand(CLI::App& app, Action& action) {
  CLI::App* cmd = app.add_subcommand(
      "calibrate",
      "Fit the turntable's rate and centre, with their uncertainty, from a sensing "
      "log (CSV t,name,x,y,z,qw,qx,qy,qz; '#' comment lines)");
  struct Flags {
    std::string path;
    bool json = false;
    std::string units = "m";
    std::string fix_center;
    double sigma_pos = 0.001;
    double sigma_yaw_deg = 1.0;
    bool no_yaw = false;
    bool trust_sigmas = false;
  };
  auto flags = std::make_shared<Flags>();
  cmd->add_option("LOG", flags->path, "sensing log (CSV)")->required();
  cmd->add_flag("--json", flags->json, "print the result as JSON (SI units)");
  cmd->add_option("--units", flags->units, "length unit of the log's positions and of --fix-center")
      ->check(CLI::IsMember({"m", "mm"}))
      ->capture_default_str();
  cmd->add_option("--fix-center", flags->fix_center, "hold the centre at X,Y (log units)");
  cmd->add_option("--sigma-pos", flags->sigma_pos, "position noise per axis (m)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--sigma-yaw-deg", flags->sigma_yaw_deg, "yaw noise (degrees)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_flag("--no-yaw", flags->no_yaw, "fit positions only");
  cmd->add_flag("--trust-sigmas", flags->trust_sigmas,
                "take the sigmas as the true noise; by default the covariance is scaled by the "
                "reduced chi-square, so a wrong sigma does not give a wrong uncertainty");
  cmd->callback([&action, flags] {
    api::CalibrateSettings settings;
    settings.units = flags->units;
    if (!flags->fix_center.empty())
      settings.fix_center = ParsePair(flags->fix_center, "--fix-center");
    settings.sigma_pos_m = flags->sigma_pos;
    settings.sigma_yaw_deg = flags->sigma_yaw_deg;
    settings.no_yaw = flags->no_yaw;
    settings.trust_sigmas = flags->trust_sigmas;
    const estimators::TurntableFitOptions options = api::FitOptions(settings);
    const double scale = api::LengthScale(flags->units);
    action = [flags, scale, options] {
      estimators::SensingLog log;
      try {
        log = estimators::ReadSensingLog(flags->path, scale);
      } catch (const estimators::SensingLogError& e) {
        throw BadInput(std::string("calibrate: ") + e.what());
      }
      for (const std::string& w : log.warnings) std::cerr << "lynxstack: warning: " << w << "\n";
      const estimators::TurntableFitResult fit = estimators::FitTurntable(log.samples, options);
      if (flags->json) {
        std::cout << api::FitToJson(fit, options, log.warnings, log.comments).dump(2) << "\n";
      } else if (fit.ok()) {
        char line[256];
        std::snprintf(line, sizeof line, "omega   %.6f +/- %.6f rad/s\n",
                      fit.estimate.omega_rad_per_s, fit.omega_std_rad_per_s);
        std::cout << line;
        if (options.fixed_center_m) {
          std::snprintf(line, sizeof line, "centre  (%.3f, %.3f) mm (fixed)\n",
                        fit.estimate.center_m.x() * 1e3, fit.estimate.center_m.y() * 1e3);
        } else {
          std::snprintf(line, sizeof line, "centre  (%.3f +/- %.3f, %.3f +/- %.3f) mm\n",
                        fit.estimate.center_m.x() * 1e3, fit.center_std_m.x() * 1e3,
                        fit.estimate.center_m.y() * 1e3, fit.center_std_m.y() * 1e3);
        }
        std::cout << line;
        std::snprintf(line, sizeof line, "height  %.3f mm (block centres)\n",
                      fit.estimate.height_m * 1e3);
        std::cout << line;
        std::cout << "block            radius (mm)          phase (rad)  samples  outliers  note\n";
        for (const auto& b : fit.blocks) {
          if (!b.on_table) {
            std::snprintf(line, sizeof line,
                          "%-16s %-20s %-12s %7d  %8s  did not move: not on the table\n",
                          b.name.c_str(), "-", "-", b.samples, "-");
          } else {
            char note[64] = "";
            if (b.left_table)
              std::snprintf(note, sizeof note, "left the table at t = %.2f s", b.left_at_s);
            std::snprintf(line, sizeof line, "%-16s %8.3f +/- %-7.3f %12.4f %8d  %8d  %s\n",
                          b.name.c_str(), b.radius_m * 1e3, b.radius_std_m * 1e3, b.phase_rad,
                          b.samples_used, b.outliers, note);
          }
          std::cout << line;
        }
        std::snprintf(line, sizeof line,
                      "residual rms %.3f mm (3-D), yaw %.3f deg; reduced chi-square %.3f; "
                      "%d samples used, %d outliers rejected\n",
                      fit.position_residual_rms_m * 1e3, fit.yaw_residual_rms_rad * 180 / M_PI,
                      fit.reduced_chi_square, fit.samples_used, fit.outliers);
        std::cout << line;
        const auto truth = log.comments.find("true_turntable_rate_rad_per_s");
        if (truth != log.comments.end()) {
          std::cout << "log comment: true_turntable_rate_rad_per_s=" << truth->second << "\n";
        }
      }
      if (!fit.ok()) {
        std::cerr << "lynxstack: calibrate: " << flags->path << ": "
                  << estimators::ToString(fit.status) << ": " << fit.message << "\n";
        return kExitFailure;
      }
      return kExitOk;
    };
  });
}

}  // namespace lynxstack::app
