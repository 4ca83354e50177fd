#pragma once

// The optimal policy's settings (optimal_policy.h): its model of the match,
// how it treats the other arm, and which of its behaviours are on.

#include "lynxstack/control/belief/opponent.h"
#include "lynxstack/control/policies/policy.h"
#include "lynxstack/control/policies/race.h"
#include "lynxstack/control/policies/tower_builder.h"
#include "lynxstack/control/skills/nudge_skill.h"
#include "lynxstack/estimators/turntable_tracker.h"

namespace lynxstack::control {

struct OptimalPolicyOptions {
  BlockSet blocks = BlockSet::kAll;
  // The turntable tracker's (estimators/turntable_tracker.h); its
  // solve_every is PolicyOptions' tracker_solve_every.
  estimators::TrackerOptions tracker;
  double squeeze_mm = -15.0;
  // The gripper comes down on a turning block this open: 5 mm each side of
  // the block, so the pads' outsides are 8 mm closer in than fully open and
  // clear more neighbours.
  double intercept_open_mm = 18.0;
  // The decision's model of the match (match_plan.h): its length and the
  // measured times of a static and a dynamic cycle (pick and place).
  double match_duration_s = 60.0;
  double static_cycle_s = 2.8;
  double dynamic_cycle_s = 3.8;
  // The race for the turntable (race.h): which blocks the opponent is at,
  // whether taken ones are parked while it races.
  RaceOptions race;
  // The other arm as the policy sees it (opponent.h): its arm is forecast
  // (arm_forecast.h) and the planners keep clear of its occupancy (forecast
  // off is refused: OptimalPolicy throws std::invalid_argument).
  OpponentOptions opponent = ForecastingOpponent();
  double race_retry_s = 0.5;                 // a block refused so is tried again after this
  double opponent_value_per_dynamic = 20.0;  // MatchPlanInputs
  double opponent_watch_s = 0.1;             // the first decision waits this long
  // And, until the other arm has come down to the
  // table's blocks, at most this long while it moves, or this long for it
  // to move at all (optimal_policy.cc, WatchingTheOtherArm).
  double opponent_intent_watch_s = 1.5;
  double opponent_active_watch_s = 0.3;
  // In a race: the table's right of way is red's. Two
  // arms that play by these rules from a mirror-symmetric start set off
  // for the table in the same tick, and each, seeing the other come, gives
  // its approach up (optimal_decisions.cc, GivingWay). So blue, about to
  // start an interception while the other arm is off the table, first
  // watches it this long: if it sets off, blue's plan sees it coming.
  double blue_gives_way_s = 0.3;
  double race_wait_s = 1.0;  // waiting for a turntable block before a static cycle
  // A racer away from the table, expected back (TableVisits) no sooner
  // than this, or away for the first time (not yet timed): its window is
  // taken for a turntable block, whatever the match plan's order (the
  // statics are never contested; a window spent on one is a block the
  // racer takes on its next visit).
  double window_min_s = 1.0;
  // A racer over the table expected to leave within this (TableVisits) is
  // waited for, rather than a static cycle begun that would spend its
  // window.
  double leave_wait_s = 0.6;
  double idle_clearance_m = 0.03;  // an arm waiting nearer the other's forecast backs off
  // Regrasps for white faces when the clock allows: a set-down and a pick
  // take about this long; the rest of the work must still fit with margin.
  bool regrasp_for_white = true;
  // Statics too (a point each), when a regrasp for every turntable block
  // still to come fits as well.
  bool regrasp_statics = true;
  double regrasp_s = 3.0;
  double regrasp_margin_s = 5.0;
  // Turntable blocks first while the tracker has no estimate yet: wait over
  // the table this high, at most this long into the match.
  double ready_height_m = 0.12;
  double tracker_wait_s = 3.0;
  // When to begin the next tower (tower_builder.h).
  TowerBuilderOptions tower;
  // A block in the own goal that is on no standing stack (a fallen tower's,
  // a place that missed) is taken again and put on the tower, once nothing
  // is left on the platforms: a rebuild.
  bool rebuild_from_goal = true;
  // Turntable blocks none of which has a face the open fingers can come
  // down on clear of the others (a cluster) are pushed apart (nudge.h).
  bool nudge_clusters = true;
  NudgeSkillOptions nudge;
};

}  // namespace lynxstack::control
