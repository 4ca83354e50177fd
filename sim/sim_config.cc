#include "lynxstack/sim/sim_config.h"

#include <cmath>
#include <set>

#include "lynxstack/core/field_check.h"

namespace lynxstack::sim {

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
  FieldCheck check(why);
  check.Greater("rate_hz", rate_hz, 0.0)
      .AtMost("rate_hz", rate_hz, 1000.0)
      .AtLeast("latency_s", latency_s, 0.0)
      .AtMost("latency_s", latency_s, 1.0)
      .AtLeast("position_noise_m", position_noise_m, 0.0)
      .Finite("position_noise_m", position_noise_m)
      .AtLeast("yaw_noise_rad", yaw_noise_rad, 0.0)
      .Finite("yaw_noise_rad", yaw_noise_rad)
      .AtLeast("dropout_probability", dropout_probability, 0.0)
      .Below("dropout_probability", dropout_probability, 1.0);
  return check.ok();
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
  FieldCheck check(why);
  check.AtLeast("rate_rad_per_s", rate_rad_per_s, -10.0)
      .AtMost("rate_rad_per_s", rate_rad_per_s, 10.0)
      .Finite("drift_rad_per_s2", drift_rad_per_s2)
      .Finite("step_rate_rad_per_s", step_rate_rad_per_s)
      // Infinite: no step.
      .That(!std::isnan(step_time_s), "step_time_s = nan: must be a time or infinite");
  return check.ok();
}

bool KnockConfig::IsValid(std::string* why) const {
  FieldCheck check(why);
  check.That(!std::isnan(t_s), "t_s = nan: must be a time or infinite (never)")
      .AtLeast("speed_m_per_s", speed_m_per_s, 0.0)
      .AtMost("speed_m_per_s", speed_m_per_s, 10.0)
      .AtLeast("upward_m_per_s", upward_m_per_s, 0.0)
      .AtMost("upward_m_per_s", upward_m_per_s, 10.0);
  return check.ok();
}

bool PhysicsConfig::IsValid(std::string* why) const {
  FieldCheck check(why);
  check.Greater("time_step_s", time_step_s, 0.0)
      .AtMost("time_step_s", time_step_s, 0.01)
      .AtLeast("solver_iterations", solver_iterations, 1)
      .AtMost("solver_iterations", solver_iterations, 1000)
      .AtLeast("uncoupled_residual_m2_per_s2", uncoupled_residual_m2_per_s2, 0.0)
      .Below("uncoupled_residual_m2_per_s2", uncoupled_residual_m2_per_s2, 1e-2)
      .AtLeast("sleep_linear_speed_m_per_s", sleep_linear_speed_m_per_s, 0.0)
      .Below("sleep_linear_speed_m_per_s", sleep_linear_speed_m_per_s, 0.1)
      .AtLeast("sleep_angular_speed_rad_per_s", sleep_angular_speed_rad_per_s, 0.0)
      .Below("sleep_angular_speed_rad_per_s", sleep_angular_speed_rad_per_s, 1.0);
  const std::pair<const char*, double> non_negative[] = {
      {"block_friction", block_friction},
      {"finger_friction", finger_friction},
      {"surface_friction", surface_friction},
      {"link_friction", link_friction},
      {"finger_torsional_friction_m", finger_torsional_friction_m},
      {"block_contact_stiffness_N_per_m", block_contact_stiffness_N_per_m},
      {"block_contact_damping_N_s_per_m", block_contact_damping_N_s_per_m},
      {"gravity_m_per_s2", gravity_m_per_s2}};
  for (const auto& [field, value] : non_negative)
    check.AtLeast(field, value, 0.0).Finite(field, value);
  check.Greater("collision_margin_m", collision_margin_m, 0.0)
      .Below("collision_margin_m", collision_margin_m, 0.005);
  return check.ok();
}

bool SimConfig::IsValid(std::string* why) const {
  std::string sensing_why, turntable_why, physics_why, knock_why;
  const bool sensing_ok = sensing.IsValid(&sensing_why);
  const bool knock_ok = knock.IsValid(&knock_why);
  const bool turntable_ok = turntable.IsValid(&turntable_why);
  const bool physics_ok = physics.IsValid(&physics_why);
  FieldCheck check(why);
  check.Nested("sensing", sensing_ok, sensing_why)
      .Nested("turntable", turntable_ok, turntable_why)
      .Nested("physics", physics_ok, physics_why)
      .Nested("knock", knock_ok, knock_why)
      .AtLeast("settle_time_s", settle_time_s, 0.0)
      .AtMost("settle_time_s", settle_time_s, 10.0)
      .AtLeast("control_period_s", control_period_s, physics.time_step_s)
      .AtMost("control_period_s", control_period_s, 1.0);
  if (!check.ok()) return false;
  const double steps = control_period_s / physics.time_step_s;
  check
      .That(std::abs(steps - std::round(steps)) <= 1e-9,
            "control_period_s = " + std::to_string(control_period_s) +
                ": must be a whole number of physics.time_step_s")
      .Greater("match_duration_s", match_duration_s, 0.0)
      .AtMost("match_duration_s", match_duration_s, 3600.0);
  std::set<std::string> names;
  for (std::size_t i = 0; i < initial_blocks.size(); ++i) {
    const BlockState& b = initial_blocks[i];
    const std::string field = "initial_blocks[" + std::to_string(i) + "]";
    check
        .That(ParseBlockName(b.name).has_value(),
              field + ".name = '" + b.name + "': must be a course block")
        .That(names.insert(b.name).second, field + ".name = '" + b.name + "': repeated")
        .That(b.X_WB.matrix().allFinite(), field + ".X_WB: must be finite");
  }
  return check.ok();
}

}  // namespace lynxstack::sim
