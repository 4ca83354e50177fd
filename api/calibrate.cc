#include "lynxstack/api/calibrate.h"

#include <cmath>

namespace lynxstack::api {

double LengthScale(const std::string& units) {
  if (units == "m") return 1.0;
  if (units == "mm") return 1e-3;
  throw BadRequest("calibrate: --units: not m or mm: '" + units + "'");
}

estimators::TurntableFitOptions FitOptions(const CalibrateSettings& s) {
  const double scale = LengthScale(s.units);
  if (!(s.sigma_pos_m > 0.0) || !std::isfinite(s.sigma_pos_m)) {
    throw BadRequest("calibrate: --sigma-pos: not a positive number: " +
                     std::to_string(s.sigma_pos_m));
  }
  if (!(s.sigma_yaw_deg > 0.0) || !std::isfinite(s.sigma_yaw_deg)) {
    throw BadRequest("calibrate: --sigma-yaw-deg: not a positive number: " +
                     std::to_string(s.sigma_yaw_deg));
  }
  estimators::TurntableFitOptions options;
  options.position_sigma_m = s.sigma_pos_m;
  options.yaw_sigma_rad = s.sigma_yaw_deg * M_PI / 180.0;
  options.use_yaw = !s.no_yaw;
  options.scale_covariance_by_residuals = !s.trust_sigmas;
  if (s.fix_center) options.fixed_center_m = *s.fix_center * scale;
  std::string why;
  if (!options.IsValid(&why)) throw BadRequest("calibrate: " + why);
  return options;
}

nlohmann::ordered_json FitToJson(const estimators::TurntableFitResult& fit,
                                 const estimators::TurntableFitOptions& options,
                                 const std::vector<std::string>& log_warnings,
                                 const std::map<std::string, std::string>& log_comments) {
  nlohmann::ordered_json out;
  out["status"] = estimators::ToString(fit.status);
  if (!fit.ok()) out["message"] = fit.message;
  out["omega"] = fit.estimate.omega_rad_per_s;
  out["omega_std"] = fit.omega_std_rad_per_s;
  out["center"] = {fit.estimate.center_m.x(), fit.estimate.center_m.y()};
  out["center_std"] = {fit.center_std_m.x(), fit.center_std_m.y()};
  out["center_fixed"] = options.fixed_center_m.has_value();
  out["height"] = fit.estimate.height_m;
  out["t_ref"] = fit.estimate.t_ref_s;
  nlohmann::ordered_json blocks = nlohmann::ordered_json::array();
  for (const auto& b : fit.blocks) {
    nlohmann::ordered_json j = {{"name", b.name}, {"on_table", b.on_table}};
    if (b.on_table) {
      j["radius"] = b.radius_m;
      j["radius_std"] = b.radius_std_m;
      j["phase"] = b.phase_rad;
      j["yaw"] = b.yaw_rad;
    }
    j["samples"] = b.samples_used;
    j["samples_in_log"] = b.samples;
    j["outliers"] = b.outliers;
    j["left_table"] = b.left_table;
    if (b.left_table) j["left_at"] = b.left_at_s;
    blocks.push_back(j);
  }
  out["blocks"] = blocks;
  out["residual_rms"] = fit.position_residual_rms_m;
  out["yaw_residual_rms"] = fit.yaw_residual_rms_rad;
  out["reduced_chi_square"] = fit.reduced_chi_square;
  out["samples_used"] = fit.samples_used;
  out["outliers"] = fit.outliers;
  nlohmann::ordered_json warnings = nlohmann::ordered_json::array();
  for (const auto& w : log_warnings) warnings.push_back(w);
  for (const auto& w : fit.warnings) warnings.push_back(w);
  out["warnings"] = warnings;
  if (!log_comments.empty()) out["log_comments"] = log_comments;
  return out;
}

}  // namespace lynxstack::api
