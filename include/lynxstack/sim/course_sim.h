#pragma once

// The MEAM 520 course world simulated in Bullet (double precision): two AL5D
// arms as articulated bodies driven by the course's PID effort controllers,
// parallel grippers that hold blocks by friction only, the turning table, the
// six platforms and the 13 blocks. No Bullet type appears here.
//
// Time. The world clock starts when the blocks are spawned at their
// randomised poses (block_randomizer.h); they settle for settle_time_s with
// the arms at rest; then the match clock t starts at 0 and runs for
// match_duration_s. Step() advances one control period (20 ms): the current
// set-points of both arms are held over its physics steps
// (SimConfig::time_step_s, 4 ms by default).
//
// Ground truth (TrueBlockStates, TrueArmState) is for the referee, replays
// and tests; policies get Observations (Observe), which carry only sensing.
//
// Deterministic: the same config gives the same trajectories, bit for bit
// (one thread, fixed steps, seeded streams, no wall clock).

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "lynxstack/core/arm_io.h"
#include "lynxstack/core/course_world.h"
#include "lynxstack/core/referee.h"
#include "lynxstack/sim/sim_config.h"

namespace lynxstack::sim {

enum class SimEventKind {
  kGrasp,       // a block came into contact with both fingers of an arm
  kRelease,     // it left contact with them
  kArmContact,  // the two arms touched (start of a contact)
  kOutOfPlay,   // a block fell below the platforms (centre z < -0.5 m)
  kKnock,       // a block was struck (SimConfig::knock)
};

const char* ToString(SimEventKind kind);

struct SimEvent {
  double t_s = 0.0;  // match clock
  SimEventKind kind = SimEventKind::kGrasp;
  std::string arm;    // "red" or "blue" for grasp/release; empty otherwise
  std::string block;  // the block, for grasp/release/out-of-play/knock
};

// A named rigid part, its pose and its collision box, for replays and
// viewers: each block, each arm link. Every part is a box centred on X_W.
struct BodyPose {
  std::string name;
  Eigen::Isometry3d X_W = Eigen::Isometry3d::Identity();
  Eigen::Vector3d box_half_extents_m = Eigen::Vector3d::Zero();
};

class CourseSim {
 public:
  // Builds the world, spawns the blocks and settles them. Throws
  // std::invalid_argument if the config is not valid (SimConfig::IsValid).
  explicit CourseSim(const SimConfig& config);
  ~CourseSim();
  CourseSim(const CourseSim&) = delete;
  CourseSim& operator=(const CourseSim&) = delete;

  const SimConfig& config() const;
  double time_s() const;  // match clock
  bool match_over() const;

  // The set-points an arm's controllers track from the next step on. Arm
  // positions are clamped to the joint limits and the gripper to
  // [-15, 30] mm, as the course's controller did. A command with a
  // non-finite entry is refused (returns false) and the previous one kept.
  bool SetCommand(Team team, const JointCommand& command);
  const JointCommand& command(Team team) const;

  // The course's set_pos(): clamp to the limits, then move the arm set-point
  // linearly from the measured configuration to the target over
  // max(ceil(80 * max_i |dq_i|), 2) way-points, one per control tick (about
  // 0.6 rad/s on the largest joint); the gripper jumps to its command.
  // SetCommand cancels it. Refused (false, nothing changes) if not finite.
  bool SetPositionInterpolated(Team team, const JointVector& q_target, double gripper_mm);
  bool Interpolating(Team team) const;

  // One control period of physics.
  void Step();

  // What `team`'s policy sees now (sensing since its previous observation).
  Observation Observe(Team team);

  // Ground truth.
  ArmState TrueArmState(Team team) const;
  std::vector<BlockState> TrueBlockStates() const;
  // Linear (m/s) and angular (rad/s) velocity of each block, in the order of
  // TrueBlockStates, as the course's get_object_state twists.
  std::vector<Eigen::Matrix<double, 6, 1>> TrueBlockTwists() const;
  // Whether each block is asleep (PhysicsConfig::allow_sleeping), in the
  // order of TrueBlockStates: a diagnostic of the simulation's work.
  std::vector<bool> BlocksAsleep() const;
  // Every block and arm link, named "cube_static1", "red/link2",
  // "blue/finger_left", ...
  std::vector<BodyPose> BodyPoses() const;
  // For each block, in the order of TrueBlockStates: when each arm (red,
  // blue) last touched it with any of its links (match clock; -infinity if
  // it never has).
  std::vector<std::array<double, 2>> LastArmTouches() const;
  // Whether `team`'s arm touched anything but itself within the last 0.3 s.
  bool IsCollided(Team team) const;
  // Events so far, in time order.
  const std::vector<SimEvent>& events() const;
  // The turntable's true rate (rad/s) and the angle it has turned (rad)
  // since the world clock started.
  double TurntableRate() const;
  double TurntableAngle() const;

  MatchScore Score(const RefereeOptions& options = {}) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lynxstack::sim
