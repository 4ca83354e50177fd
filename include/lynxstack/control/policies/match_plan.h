#pragma once

// The optimal policy's choice of what to do next, by the points it expects
// at the end of the match (the seed report's 3.1.2 plan, with the clock and
// the opponent in it).
//
// A tower's k-th block scores V (2k + S): a static (V = 1) placed now lifts
// every block above it by a layer, 2 V each, so statics go at the bottom
// and dynamics (V = 3) on top, if there is time for all. With an opponent
// taking turntable blocks at rate lambda while any are left, each second
// spent on statics leaves lambda fewer to take. ChooseOrder simulates the
// rest of the match in expectation for every number k of statics placed
// before the dynamic blocks (then the dynamics, each got with the chance
// that one is still there, min(1, n - ours - lambda t), while that is at
// least 0.2; then the rest of the statics)
// at the measured cycle times, and returns the k whose tower scores most,
// counting for each turntable block taken what it would have been worth to
// the opponent (a match is won on the difference).

namespace lynxstack::control {

struct MatchPlanInputs {
  int tower_blocks = 0;   // already stacked
  int statics_left = 0;   // reachable statics not stacked
  int dynamics_left = 0;  // on the table
  double time_left_s = 60.0;
  double static_cycle_s = 2.8;  // pick and place, measured (docs/RESULTS.md)
  double dynamic_cycle_s = 3.8;
  double opponent_take_rate_per_s = 0.0;
  double expected_static_bonus = 0.5;  // the chance of a white face up
  double expected_dynamic_bonus = 0.6;
  // What a turntable block is worth to the opponent if it takes it instead
  // (zero when it does not play): about V (2 k + S) at its tower's layers 3
  // to 5.
  double opponent_value_per_dynamic = 0.0;
};

struct MatchPlanChoice {
  int statics_first = 0;         // statics to place before the dynamic blocks
  double expected_points = 0.0;  // added by the rest of the match, denial included
};

MatchPlanChoice ChooseOrder(const MatchPlanInputs& in);

// The expected points the rest of the match adds if k statics go first.
double ExpectedPoints(const MatchPlanInputs& in, int statics_first);

}  // namespace lynxstack::control
