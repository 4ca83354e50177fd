#pragma once

// What a match is played with: the seed, the length, the sensing, the two
// policies and their options, the world's faults, the replay, the clock.

#include <cstdint>
#include <string>
#include <vector>

#include "lynxstack/match/policy_factory.h"
#include "lynxstack/sim/sim_config.h"
#include "lynxstack/team/script_config.h"

namespace lynxstack::match {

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
  // The blocks' start; empty: the course's, randomised by the seed (a trial
  // of one interception sets its one block).
  std::vector<BlockState> initial_blocks;
  std::string replay_path;  // empty: no replay
  // The clock a script team plays on (script_policy.h); a match of built-in
  // policies is the same on both, lockstep running it as fast as it goes.
  team::Clock clock = team::Clock::kLockstep;

  bool IsValid(std::string* why) const;
};

}  // namespace lynxstack::match
