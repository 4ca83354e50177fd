#pragma once

// One simulated match: the course world in Bullet, a policy per team, the
// course's 50 Hz loop (observe, decide, command, step), the referee at the
// end. Every command passes through a CommandGuard on its way to the motors.
// Deterministic: the same options give the same match, bit for bit
// (wall times aside, which are measured, never used).

#include "lynxstack/match/match_options.h"
#include "lynxstack/match/match_result.h"

namespace lynxstack::match {

// Plays the match. Throws std::invalid_argument for invalid options and
// std::runtime_error if the replay cannot be written (outside the loop).
MatchResult PlayMatch(const MatchOptions& options);

}  // namespace lynxstack::match
