#include "lynxstack/control/policies/race.h"

#include <algorithm>

#include "lynxstack/control/belief/turntable_prediction.h"

namespace lynxstack::control {

bool Race::On(const SkillContext& ctx) const {
  if (!options_.park_when_contested || !ctx.opponent.active()) return false;
  const double since_s =
      ctx.obs.t_s - std::max(last_contested_s_, ctx.opponent.last_reached_down_s());
  // An arm that has taken a turntable block, or come down to its own
  // statics, plays the game: it races while the table has blocks (a race
  // is not forgotten then).
  const bool plays = ctx.opponent.dynamic_taken() > 0 || ctx.opponent.reached_own_statics();
  if (!plays && since_s > options_.contest_memory_s) {
    return false;
  }
  for (const RememberedBlock& b : ctx.memory.blocks()) {
    if (b.kind == BlockKind::kDynamic && b.place == BlockPlace::kTurntable) return true;
  }
  return false;
}

bool Race::Contested(const SkillContext& ctx, const RememberedBlock& b) {
  const ArmForecast& f = ctx.opponent.forecast();
  if (!f.has_state()) return false;
  // Where the block will be: the tracker's prediction if it tracks it, else
  // where it was seen.
  const estimators::BlockTrack* track =
      ctx.tracker.has_estimate() ? ctx.tracker.estimate().Find(b.name) : nullptr;
  const double top_z = course::kTurntableTopZM + course::kBlockEdgeM;
  const ArmHypothesis h = f.most_likely();
  for (double tau = 0.0; tau <= options_.contest_horizon_s + 1e-9; tau += 0.1) {
    const Eigen::Vector3d p =
        track != nullptr ? BlockMotionInBase(ctx.tracker.estimate(), *track, ctx.memory.X_BW())
                               .Position(f.t_s() + tau)
                         : b.X_BC.translation();
    const Eigen::Vector3d gripper = f.ScoredPoints(f.Predict(h, tau))[2];
    if (gripper.z() < top_z + options_.contest_height_m &&
        (gripper - p).head<2>().norm() < options_.contest_radius_m) {
      last_contested_s_ = ctx.obs.t_s;
      return true;
    }
  }
  return false;
}

}  // namespace lynxstack::control
