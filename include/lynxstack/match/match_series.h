#pragma once

// Many seeded matches with the same settings and what they add up to: the
// figures docs/RESULTS.md reports (lynxstack bench match). Each match is
// summarised from the simulator's truth (the referee's score, the final
// tower) and the policies' statistics.

#include <cstdint>
#include <optional>
#include <vector>

#include "lynxstack/match/match.h"

namespace lynxstack::match {

struct TeamSummary {
  int score = 0;
  int blocks = 0;  // in the goal box
  int static_blocks = 0;
  int dynamic_blocks = 0;
  int white_up = 0;  // side bonuses
  int max_altitude_mm = 0;
  // No block fell off a tower: the goal's blocks form straight stacks
  // (every centre within 5 mm of a layer's height, on the plate or within
  // half an edge of a block one layer below), no more stacks than the
  // policy began towers. A tower of 0 or 1 blocks stands.
  bool tower_standing = true;
  double last_place_s = 0.0;    // when the last successful place ended
  double longest_idle_s = 0.0;  // between two skills
  // Blocks on the own static platforms at the end (the truth; any block
  // within the plate's square up to 10 cm above it): statics not taken,
  // also those no grasp reaches, turntable blocks parked and not stacked.
  int blocks_left_on_platforms = 0;
  control::PolicyStatistics stats;
  control::GuardStatistics guard;
  double controller_s = 0.0;                 // the policy's Steps, timed by the match (TeamResult)
  std::optional<team::ScriptReport> script;  // a script team's
};

struct MatchSummary {
  std::uint64_t seed = 0;
  TeamSummary red, blue;
  Winner winner = Winner::kTie;
  int arm_contacts = 0;
  int out_of_play = 0;
  double wall_time_s = 0.0;
  // PlayMatches with idle_too: the wall time of the same seed and settings
  // with both arms idle (the none policy), played right after: what the
  // simulation alone costs, for the controllers' share of wall_time_s.
  std::optional<double> idle_wall_time_s;
};

MatchSummary Summarise(std::uint64_t seed, const MatchResult& r);

// Plays options with seeds first..last (inclusive), in order; with
// idle_too each seed also with both arms idle, right after it.
std::vector<MatchSummary> PlayMatches(MatchOptions options, std::uint64_t first, std::uint64_t last,
                                      bool idle_too = false);

}  // namespace lynxstack::match
