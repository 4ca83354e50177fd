#include "lynxstack/control/policies/race.h"

namespace lynxstack::control {

bool Race::On(const SkillContext& ctx) const {
  if (!options_.park_when_contested || !ctx.opponent.active()) return false;
  for (const RememberedBlock& b : ctx.memory.blocks()) {
    if (b.kind == BlockKind::kDynamic && b.place == BlockPlace::kTurntable) return true;
  }
  return false;
}

bool Race::Contested(const SkillContext& ctx, const RememberedBlock& b) const {
  const Eigen::Vector3d& p = b.X_BC.translation();
  return ctx.opponent.ReachDistanceTo(p, options_.opponent_reach_z_m) <
             options_.opponent_clearance_m ||
         (ctx.opponent.active() &&
          (ctx.opponent.gripper_B() - p).head<2>().norm() < options_.opponent_race_m);
}

}  // namespace lynxstack::control
