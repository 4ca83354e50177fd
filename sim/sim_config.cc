#include "lynxstack/sim/sim_config.h"

#include <cmath>
#include <set>

namespace lynxstack::sim {
namespace {

bool Fail(std::string* why, const std::string& message) {
  if (why != nullptr) *why = message;
  return false;
}

bool Ok(std::string* why) {
  if (why != nullptr) why->clear();
  return true;
}

bool FiniteNonNegative(double v) { return std::isfinite(v) && v >= 0.0; }

}  // namespace

SensingConfig SensingConfig::Exact() {
  SensingConfig s;
  s.name = "exact";
  s.rate_hz = 50.0;
  s.latency_s = 0.0;
  s.position_noise_m = 0.0;
  s.yaw_noise_rad = 0.0;
  s.dropout_probability = 0.0;
  return s;
}

SensingConfig SensingConfig::Camera() { return SensingConfig{}; }

bool SensingConfig::IsValid(std::string* why) const {
  if (!(std::isfinite(rate_hz) && rate_hz > 0.0 && rate_hz <= 1000.0)) {
    return Fail(why, "sensing rate_hz must be in (0, 1000]");
  }
  if (!FiniteNonNegative(latency_s) || latency_s > 1.0) {
    return Fail(why, "sensing latency_s must be in [0, 1]");
  }
  if (!FiniteNonNegative(position_noise_m) || !FiniteNonNegative(yaw_noise_rad)) {
    return Fail(why, "sensing noise must be finite and non-negative");
  }
  if (!(dropout_probability >= 0.0 && dropout_probability < 1.0)) {
    return Fail(why, "sensing dropout_probability must be in [0, 1)");
  }
  return Ok(why);
}

double TurntableConfig::RateAt(double t_s) const {
  const double base = t_s < step_time_s ? rate_rad_per_s : step_rate_rad_per_s;
  return base + drift_rad_per_s2 * t_s;
}

double TurntableConfig::AngleAt(double t_s) const {
  const double drift = 0.5 * drift_rad_per_s2 * t_s * t_s;
  if (t_s < step_time_s) return rate_rad_per_s * t_s + drift;
  return rate_rad_per_s * step_time_s + step_rate_rad_per_s * (t_s - step_time_s) + drift;
}

bool TurntableConfig::IsValid(std::string* why) const {
  if (!std::isfinite(rate_rad_per_s) || std::abs(rate_rad_per_s) > 10.0) {
    return Fail(why, "turntable rate must be finite, |rate| <= 10 rad/s");
  }
  if (!std::isfinite(drift_rad_per_s2) || !std::isfinite(step_rate_rad_per_s) ||
      std::isnan(step_time_s)) {
    return Fail(why, "turntable drift and step must be finite");
  }
  return Ok(why);
}

bool PhysicsConfig::IsValid(std::string* why) const {
  if (!(std::isfinite(time_step_s) && time_step_s > 0.0 && time_step_s <= 0.01)) {
    return Fail(why, "physics time_step_s must be in (0, 0.01]");
  }
  if (solver_iterations < 1 || solver_iterations > 1000) {
    return Fail(why, "physics solver_iterations must be in [1, 1000]");
  }
  if (!(uncoupled_residual_m2_per_s2 >= 0.0 && uncoupled_residual_m2_per_s2 < 1e-2)) {
    return Fail(why, "physics uncoupled_residual_m2_per_s2 must be in [0, 0.01)");
  }
  if (!(sleep_linear_speed_m_per_s >= 0.0 && sleep_linear_speed_m_per_s < 0.1) ||
      !(sleep_angular_speed_rad_per_s >= 0.0 && sleep_angular_speed_rad_per_s < 1.0)) {
    return Fail(why, "physics sleep thresholds must be in [0, 0.1 m/s) and [0, 1 rad/s)");
  }
  for (const double f : {block_friction, finger_friction, surface_friction, link_friction,
                         finger_torsional_friction_m}) {
    if (!FiniteNonNegative(f)) return Fail(why, "friction coefficients must be >= 0");
  }
  if (!FiniteNonNegative(block_contact_stiffness_N_per_m) ||
      !FiniteNonNegative(block_contact_damping_N_s_per_m)) {
    return Fail(why, "block contact stiffness and damping must be >= 0");
  }
  if (!(collision_margin_m > 0.0 && collision_margin_m < 0.005)) {
    return Fail(why, "collision margin must be in (0, 5 mm)");
  }
  if (!FiniteNonNegative(gravity_m_per_s2)) return Fail(why, "gravity must be >= 0");
  return Ok(why);
}

bool SimConfig::IsValid(std::string* why) const {
  if (!sensing.IsValid(why) || !turntable.IsValid(why) || !physics.IsValid(why)) return false;
  if (!FiniteNonNegative(settle_time_s) || settle_time_s > 10.0) {
    return Fail(why, "settle_time_s must be in [0, 10]");
  }
  if (!(std::isfinite(control_period_s) && control_period_s >= physics.time_step_s &&
        control_period_s <= 1.0)) {
    return Fail(why, "control_period_s must be in [physics time step, 1]");
  }
  const double steps = control_period_s / physics.time_step_s;
  if (std::abs(steps - std::round(steps)) > 1e-9) {
    return Fail(why, "control_period_s must be a whole number of physics steps");
  }
  if (!(std::isfinite(match_duration_s) && match_duration_s > 0.0 && match_duration_s <= 3600.0)) {
    return Fail(why, "match_duration_s must be in (0, 3600]");
  }
  std::set<std::string> names;
  for (const BlockState& b : initial_blocks) {
    if (!ParseBlockName(b.name))
      return Fail(why, "initial block '" + b.name + "' is not a course block");
    if (!names.insert(b.name).second) return Fail(why, "initial block '" + b.name + "' repeated");
    if (!b.X_WB.matrix().allFinite())
      return Fail(why, "initial block '" + b.name + "' pose not finite");
  }
  return Ok(why);
}

}  // namespace lynxstack::sim
