#pragma once

// A match's record of the other arm as one team saw it, tick by tick: its
// observed joint state and the goals it may head for (the blocks where
// they were last seen, the own gripper), for scoring the other arm's
// forecast (control/belief/forecast_evaluation.h) on every opponent.

#include <vector>

#include "lynxstack/control/belief/forecast_evaluation.h"
#include "lynxstack/match/match_options.h"

namespace lynxstack::match {

// Plays the match to its end; `own` is the team whose view is recorded.
// Throws as MatchSession does for invalid options.
std::vector<control::ForecastTick> RecordOtherArm(const MatchOptions& options, Team own);

// The goals an arm may head for, in the own base frame: the last sample of
// every block seen (by name, in `last_seen_W`, updated from o) and the
// own gripper.
std::vector<Eigen::Vector3d> OtherArmGoals(const Observation& o,
                                           std::vector<BlockSample>* last_seen_W);

}  // namespace lynxstack::match
