#pragma once

// What a match gives: the referee's score, each team's statistics (its
// policy's, its command guard's, a script's report, its controller's time
// a tick), the simulator's events and the final world.

#include <optional>
#include <vector>

#include "lynxstack/control/motion/command_guard.h"
#include "lynxstack/control/policies/policy.h"
#include "lynxstack/core/referee.h"
#include "lynxstack/match/world_statistics.h"
#include "lynxstack/sim/course_sim.h"
#include "lynxstack/team/script_config.h"

namespace lynxstack::match {

struct TeamResult {
  PolicyKind policy = PolicyKind::kNone;
  control::PolicyStatistics stats;
  control::GuardStatistics guard;            // the team's commands the command guard replaced
  std::optional<team::ScriptReport> script;  // a script team's
  // Each tick's Step of the team's policy, timed by the match (metrics only).
  std::vector<double> controller_ms;
  WorldStatistics world;  // what it did, as the world saw it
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

}  // namespace lynxstack::match
