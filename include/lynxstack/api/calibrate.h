#pragma once

// Calibrating the turntable from a sensing log, as `lynxstack calibrate`
// and lynxstack.calibrate() do: the fit's options from the command's
// settings, and its result as the JSON the command prints.

#include <Eigen/Core>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "lynxstack/api/bad_request.h"
#include "lynxstack/estimators/turntable_fit.h"

namespace lynxstack::api {

struct CalibrateSettings {
  std::string units = "m";                    // of the log's positions and of fix_center: m or mm
  std::optional<Eigen::Vector2d> fix_center;  // hold the centre here (units)
  double sigma_pos_m = 0.001;                 // position noise per axis
  double sigma_yaw_deg = 1.0;
  bool no_yaw = false;        // fit positions only
  bool trust_sigmas = false;  // else the covariance is scaled by the reduced chi-square
};

// 1 for m, 1e-3 for mm; BadRequest otherwise.
double LengthScale(const std::string& units);

// The fit's options; BadRequest naming the command's flag for a bad value.
estimators::TurntableFitOptions FitOptions(const CalibrateSettings& settings);

// {"status", ["message",] "omega", "omega_std", "center", "center_std",
//  "center_fixed", "height", "t_ref", "blocks": [...], "residual_rms",
//  "yaw_residual_rms", "reduced_chi_square", "samples_used", "outliers",
//  "warnings", ["log_comments"]}; SI units.
nlohmann::ordered_json FitToJson(const estimators::TurntableFitResult& fit,
                                 const estimators::TurntableFitOptions& options,
                                 const std::vector<std::string>& log_warnings,
                                 const std::map<std::string, std::string>& log_comments);

}  // namespace lynxstack::api
