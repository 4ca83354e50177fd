#pragma once

// One simulated match: the course world in Bullet, a policy per team, the
// course's 50 Hz loop (observe, decide, command, step), the referee at the
// end. Every command passes through a CommandGuard on its way to the motors.
// Deterministic: the same options give the same match, bit for bit
// (wall times aside, which are measured, never used).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "lynxstack/control/command_guard.h"
#include "lynxstack/control/policy.h"
#include "lynxstack/core/referee.h"
#include "lynxstack/sim/course_sim.h"
#include "lynxstack/sim/sim_config.h"

namespace lynxstack::control {

struct MatchOptions {
  std::uint64_t seed = 1;
  double duration_s = 60.0;
  sim::SensingConfig sensing = sim::SensingConfig::Camera();
  PolicyKind red = PolicyKind::kOptimal;
  PolicyKind blue = PolicyKind::kSeed;
  PolicyOptions red_options, blue_options;
  // The world's rate (a step mid-match is a fault to play through) and a
  // knock (sim_config.h); by default the course's 0.5 rad/s and none.
  sim::TurntableConfig turntable;
  sim::KnockConfig knock;
  std::string replay_path;  // empty: no replay
  // The clock a script team plays on (script_policy.h); a match of built-in
  // policies is the same on both, lockstep running it as fast as it goes.
  team::Clock clock = team::Clock::kLockstep;

  bool IsValid(std::string* why) const;
};

struct TeamResult {
  PolicyKind policy = PolicyKind::kNone;
  PolicyStatistics stats;
  GuardStatistics guard;                     // the team's commands the command guard replaced
  std::optional<team::ScriptReport> script;  // a script team's
  // Each tick's Step of the team's policy, timed by the match (metrics only).
  std::vector<double> controller_ms;
};

struct MatchResult {
  MatchScore score;
  TeamResult red, blue;
  std::vector<sim::SimEvent> events;
  std::vector<BlockState> final_blocks;
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;
  // Realtime with a script: how late the latest of the ticks began after its wall
  // deadline. A command arrives at most one period plus this before the
  // simulator applies it.
  std::optional<double> realtime_max_late_s;
  const TeamResult& team(Team t) const { return t == Team::kRed ? red : blue; }
};

// Plays the match. Throws std::invalid_argument for invalid options and
// std::runtime_error if the replay cannot be written (outside the loop).
MatchResult PlayMatch(const MatchOptions& options);

}  // namespace lynxstack::control
