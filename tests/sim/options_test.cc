// The simulator's configuration: defaults valid, each bad field named
// (nested ones as sensing.*, turntable.*, physics.*).

#include <gtest/gtest.h>

#include <cmath>

#include "lynxstack/sim/sim_config.h"
#include "test_utils/options_checks.h"

namespace lynxstack::sim {
namespace {

using lynxstack::test::ExpectDefaultsValidAndEachBadFieldNamed;
const double kNan = std::nan("");

TEST(SensingConfig, DefaultsValidAndEachBadFieldNamed) {
  ExpectDefaultsValidAndEachBadFieldNamed<SensingConfig>({
      {"rate_hz", [](auto& o) { o.rate_hz = 0.0; }},
      {"rate_hz", [](auto& o) { o.rate_hz = 2000.0; }},
      {"latency_s", [](auto& o) { o.latency_s = -0.01; }},
      {"latency_s", [](auto& o) { o.latency_s = 2.0; }},
      {"position_noise_m", [](auto& o) { o.position_noise_m = INFINITY; }},
      {"yaw_noise_rad", [](auto& o) { o.yaw_noise_rad = -1.0; }},
      {"dropout_probability", [](auto& o) { o.dropout_probability = 1.0; }},
  });
  std::string why;
  EXPECT_TRUE(SensingConfig::Exact().IsValid(&why)) << why;
}

TEST(TurntableConfig, DefaultsValidAndEachBadFieldNamed) {
  ExpectDefaultsValidAndEachBadFieldNamed<TurntableConfig>({
      {"rate_rad_per_s", [](auto& o) { o.rate_rad_per_s = 11.0; }},
      {"rate_rad_per_s", [](auto& o) { o.rate_rad_per_s = kNan; }},
      {"drift_rad_per_s2", [](auto& o) { o.drift_rad_per_s2 = INFINITY; }},
      {"step_rate_rad_per_s", [](auto& o) { o.step_rate_rad_per_s = kNan; }},
      {"step_time_s", [](auto& o) { o.step_time_s = kNan; }},
  });
}

TEST(PhysicsConfig, DefaultsValidAndEachBadFieldNamed) {
  ExpectDefaultsValidAndEachBadFieldNamed<PhysicsConfig>({
      {"time_step_s", [](auto& o) { o.time_step_s = 0.0; }},
      {"time_step_s", [](auto& o) { o.time_step_s = 0.02; }},
      {"solver_iterations", [](auto& o) { o.solver_iterations = 0; }},
      {"uncoupled_residual_m2_per_s2", [](auto& o) { o.uncoupled_residual_m2_per_s2 = 0.1; }},
      {"sleep_linear_speed_m_per_s", [](auto& o) { o.sleep_linear_speed_m_per_s = -1.0; }},
      {"sleep_angular_speed_rad_per_s", [](auto& o) { o.sleep_angular_speed_rad_per_s = 1.0; }},
      {"block_friction", [](auto& o) { o.block_friction = -0.1; }},
      {"finger_friction", [](auto& o) { o.finger_friction = kNan; }},
      {"surface_friction", [](auto& o) { o.surface_friction = INFINITY; }},
      {"link_friction", [](auto& o) { o.link_friction = -1.0; }},
      {"finger_torsional_friction_m", [](auto& o) { o.finger_torsional_friction_m = -1.0; }},
      {"block_contact_stiffness_N_per_m", [](auto& o) { o.block_contact_stiffness_N_per_m = -1; }},
      {"block_contact_damping_N_s_per_m",
       [](auto& o) { o.block_contact_damping_N_s_per_m = kNan; }},
      {"gravity_m_per_s2", [](auto& o) { o.gravity_m_per_s2 = -9.81; }},
      {"collision_margin_m", [](auto& o) { o.collision_margin_m = 0.0; }},
      {"collision_margin_m", [](auto& o) { o.collision_margin_m = 0.01; }},
  });
}

TEST(SimConfig, DefaultsValidAndEachBadFieldNamed) {
  ExpectDefaultsValidAndEachBadFieldNamed<SimConfig>({
      {"sensing.latency_s", [](auto& o) { o.sensing.latency_s = kNan; }},
      {"turntable.rate_rad_per_s", [](auto& o) { o.turntable.rate_rad_per_s = -20.0; }},
      {"physics.solver_iterations", [](auto& o) { o.physics.solver_iterations = 5000; }},
      {"settle_time_s", [](auto& o) { o.settle_time_s = 11.0; }},
      {"control_period_s", [](auto& o) { o.control_period_s = 0.001; }},
      {"control_period_s", [](auto& o) { o.control_period_s = 0.021; }},
      {"match_duration_s", [](auto& o) { o.match_duration_s = 0.0; }},
      {"initial_blocks[0].name",
       [](auto& o) {
         o.initial_blocks = {{"cube_nine", {}}};
       }},
      {"initial_blocks[1].name",
       [](auto& o) {
         o.initial_blocks = {{"cube_static1", {}}, {"cube_static1", {}}};
       }},
      {"initial_blocks[0].X_WB",
       [](auto& o) {
         o.initial_blocks = {{"cube_static1", {}}};
         o.initial_blocks[0].X_WB.translation().x() = kNan;
       }},
  });
}

}  // namespace
}  // namespace lynxstack::sim
