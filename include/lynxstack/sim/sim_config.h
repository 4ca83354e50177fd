#pragma once

// Configuration of the simulated course world. Every field has the default
// lynxstack runs with; IsValid says why a configuration cannot run.

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "lynxstack/core/arm_io.h"
#include "lynxstack/core/course_world.h"

namespace lynxstack::sim {

// How the block poses a policy sees are measured. The course gave exact
// poses at every control tick; a camera gives noisy, late, sometimes missing
// ones, which is where estimation earns its keep.
struct SensingConfig {
  std::string name = "camera";
  // Frames per second. Captures happen at multiples of 1/rate of match time.
  double rate_hz = 30.0;
  // A frame captured at t is delivered at t + latency (stamped with t).
  double latency_s = 0.050;
  // Standard deviation of the position noise, per world axis (m).
  double position_noise_m = 0.001;
  // Standard deviation of a rotation about the world z axis (rad).
  double yaw_noise_rad = 1.0 * 3.14159265358979323846 / 180.0;
  // Probability that one block is missing from one frame.
  double dropout_probability = 0.02;

  // The course's get_object_state: exact poses, one frame per control tick
  // (50 Hz), no latency, no dropouts.
  static SensingConfig Exact();
  // The default: 30 Hz, 50 ms latency, 1 mm and 1 degree noise, 2 % dropouts.
  static SensingConfig Camera();

  bool IsValid(std::string* why) const;
};

// The turntable's rate about +z (counter-clockwise seen from above):
// omega(t) = rate + drift * t, and after step_time_s it becomes step_rate
// (+ drift * t). t is the world clock (from the start of settling).
struct TurntableConfig {
  double rate_rad_per_s = 0.5;
  double drift_rad_per_s2 = 0.0;
  double step_time_s = std::numeric_limits<double>::infinity();
  double step_rate_rad_per_s = 0.0;

  double RateAt(double t_s) const;
  // The angle turned since t = 0, the integral of RateAt.
  double AngleAt(double t_s) const;
  bool IsValid(std::string* why) const;
};

// Physics settings. The defaults are those the physical validation tests
// (tests/sim) pass with.
struct PhysicsConfig {
  // 4 ms steps, 25 solver iterations: every physical validation check passes
  // here with margin, with implicit joint control, friction anchors and soft
  // block contacts (the course's Gazebo ran at 1 kHz; what 4 ms costs
  // against a 0.5 ms reference, and the search, are in docs/BENCHMARKS.md,
  // "Simulation").
  double time_step_s = 0.004;
  // Gauss-Seidel iterations for an island of coupled bodies (a stack, an arm
  // and what it touches). An island of uncoupled bodies, each touching only
  // static or kinematic bodies (a block resting on a platform, riding the
  // turntable or landing alone), stops early, once a sweep's velocity
  // corrections summed in squares fall below the residual (m^2/s^2; 1e-8:
  // 0.1 mm/s in all, 0.4 um of motion a step). Dropped blocks then settle
  // where a full solve puts them, to the landings' own sensitivity
  // (internal::IslandSolver; a test; the figures in docs/BENCHMARKS.md).
  int solver_iterations = 25;
  double uncoupled_residual_m2_per_s2 = 1e-8;
  double gravity_m_per_s2 = 9.81;
  // Friction coefficients; Bullet multiplies those of the two bodies.
  double block_friction = 1.0;
  double finger_friction = 0.7;   // The course: 0.7 to 1.0
  double surface_friction = 0.6;  // platforms, turntable, ground
  double link_friction = 0.5;     // other arm links
  // Torsional friction of a finger pad's contact patch, as a length: the
  // resisting torque about the contact normal is at most this times the
  // normal force. A uniformly pressed disc of radius a gives (2/3) mu a;
  // with mu = 0.7 and the ~7 mm patch of a 20 mm block, 3 mm. Bullet's point
  // contacts alone under-resist this twist (a squeezed block pivoted about
  // the squeeze axis in the validation runs without it).
  double finger_torsional_friction_m = 0.003;
  double collision_margin_m = 0.0005;
  // A block whose speeds stay under these thresholds for 2 s (Bullet's
  // deactivation time) sleeps, with everything in its island, until a
  // moving body's box reaches it: a block resting on a platform costs
  // nothing until an arm comes. A resting block's speeds are microns per
  // second; a block tipping or sliding passes 2 mm/s or 0.05 rad/s within
  // a few steps. The turntable, kinematic, keeps the blocks on it awake;
  // the arms never sleep. Bullet's defaults (0.8 m/s, 1 rad/s) are for
  // metre-scale bodies.
  bool allow_sleeping = true;
  double sleep_linear_speed_m_per_s = 0.002;
  double sleep_angular_speed_rad_per_s = 0.05;
  // The joint controllers' PID laws taken at the end of each step, coupled
  // through the arm's inverse mass matrix (SolveImplicitEfforts). The
  // explicit laws need D dt (M^-1)_jj < 2, which the light wrist nearly
  // breaks already at 2 ms, and their velocity rule lets light joints
  // overshoot their limits by (tau_max / I) dt a step.
  bool implicit_joint_control = true;
  // Static friction that holds position, not only velocity: every contact of
  // a block (table, platform, block, finger pad) keeps its points while its
  // force is inside the friction cone, and the solver corrects their
  // tangential drift (Bullet's CF_HAS_FRICTION_ANCHOR, friction ERP 0.2).
  // Without them a block carried on a curve creeps by about a dt^2 / 2 a
  // step along the pads (measured: docs/BENCHMARKS.md).
  bool friction_anchors = true;
  // Each contact point of a block is a spring-damper (Bullet's contact
  // stiffness and damping, integrated implicitly as ERP and CFM) instead of
  // a rigid constraint; 0 stiffness makes them rigid. Per point 2000 N/m and
  // 7.6 N s/m, critically damped for the block's 7.3 g (Bullet puts two
  // blocks' stiffnesses in series, 1000 N/m, and adds their dampings). A
  // block resting on its 4 corner points has a 1 ms time constant
  // (sqrt(4 k / m) = 1050 rad/s; MuJoCo's default is 20 ms) and sinks 9 um.
  // Rigid contacts let a 9-block tower rock and fall at 4 ms steps, at some
  // solver iteration counts and not others (how low a tower sits either
  // way: docs/BENCHMARKS.md).
  double block_contact_stiffness_N_per_m = 2000.0;
  double block_contact_damping_N_s_per_m = 7.6;

  bool IsValid(std::string* why) const;
};

// A disturbance (a fault to play through): at match time t_s, the block
// riding the turntable farthest from its axis (the first by name on a tie;
// not one in a gripper) is struck, its velocity changed by speed_m_per_s
// horizontally away from the axis and upward_m_per_s up. A real impulse in
// the physics: the block flies off the table, or, near the axis, slides.
// With no block on the table then, nothing happens.
struct KnockConfig {
  double t_s = std::numeric_limits<double>::infinity();  // never
  double speed_m_per_s = 1.0;
  double upward_m_per_s = 0.5;

  bool IsValid(std::string* why) const;
};

struct SimConfig {
  // Seeds the block randomiser and (through derived streams) the sensing.
  std::uint64_t seed = 1;
  // If not empty, the blocks start at these poses instead of the
  // randomiser's (a scenario: a tower to test, a block to grasp). Names must
  // be course block names, each at most once; blocks not listed are not in
  // the world.
  std::vector<BlockState> initial_blocks;
  SensingConfig sensing = SensingConfig::Camera();
  TurntableConfig turntable;
  PhysicsConfig physics;
  KnockConfig knock;
  // The blocks are dropped from their spawn poses and left to settle this
  // long, arms at rest, before the match clock starts.
  double settle_time_s = 1.0;
  double control_period_s = kControlPeriodS;  // the course's 50 Hz control loop
  double match_duration_s = 60.0;

  bool IsValid(std::string* why) const;
};

}  // namespace lynxstack::sim
