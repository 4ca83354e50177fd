#include "lynxstack/control/policies/match_plan.h"

#include <algorithm>

namespace lynxstack::control {

double ExpectedPoints(const MatchPlanInputs& in, int statics_first) {
  double t = 0.0, points = 0.0, layer = in.tower_blocks + 1;
  int statics = in.statics_left;
  double dynamics_taken = 0.0;
  // A block placed with probability p (1 for a static) adds p V (2 layer +
  // S) and lifts the next by p layers.
  const auto place = [&](double p, double value, double bonus, double cycle) {
    if (t + cycle > in.time_left_s) return false;
    t += cycle;
    points += p * value * (2.0 * layer + bonus);
    layer += p;
    return true;
  };
  for (int k = 0; k < statics_first && statics > 0; ++k, --statics) {
    if (!place(1.0, 1.0, in.expected_static_bonus, in.static_cycle_s)) return points;
  }
  // The opponent takes turntable blocks at its rate while there are any:
  // when a grasp would come, n - ours - lambda t are expected to be left,
  // and a grasp gets one with that probability (at most 1); it is not
  // worth trying below a chance of 0.2.
  while (true) {
    const double on_table =
        in.dynamics_left - dynamics_taken - in.opponent_take_rate_per_s * (t + in.dynamic_cycle_s);
    const double p = std::min(1.0, on_table);
    if (p < 0.2) break;
    if (!place(p, 3.0, in.expected_dynamic_bonus, in.dynamic_cycle_s)) return points;
    points += p * in.opponent_value_per_dynamic;
    dynamics_taken += p;
  }
  for (; statics > 0; --statics) {
    if (!place(1.0, 1.0, in.expected_static_bonus, in.static_cycle_s)) break;
  }
  return points;
}

MatchPlanChoice ChooseOrder(const MatchPlanInputs& in) {
  MatchPlanChoice best;
  best.expected_points = -1.0;
  // From all statics first down: ties keep statics at the bottom.
  for (int k = in.statics_left; k >= 0; --k) {
    const double p = ExpectedPoints(in, k);
    if (p > best.expected_points + 1e-9) best = {k, p};
  }
  return best;
}

}  // namespace lynxstack::control
