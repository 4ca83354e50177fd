#include "lynxstack/control/policies/rebuild.h"

#include <cmath>

#include "lynxstack/control/policies/pick_clearance.h"
#include "lynxstack/core/course_world.h"
#include "lynxstack/core/inverse_kinematics.h"

namespace lynxstack::control {

Rebuild::Rebuild(const LynxModel& model, bool enabled, const PickOptions& pick)
    : model_(model), enabled_(enabled), pick_(pick) {}

std::optional<GoalPick> Rebuild::Best(const SkillContext& ctx, const RememberedBlock& b,
                                      const std::set<std::string>& standing,
                                      const TowerBuilder& tower, const RetryClock& retries) const {
  if (!enabled_ || standing.count(b.name)) return std::nullopt;
  // (Tried twice in vain, it is left: its hover may be reachable only
  // through a tower's column.)
  const auto tries = failures_.find(b.name);
  if (tries != failures_.end() && tries->second >= 2) return std::nullopt;
  if (!retries.MayTry(b.name, ctx.obs.t_s)) return std::nullopt;
  if (!NothingOn(ctx.memory, b)) return std::nullopt;
  const JointVector q_ref = ctx.arm.ReferenceQ(ctx.obs.t_s);
  CubeGraspOptions go;
  go.include_side_grasps = false;
  go.q_reference = q_ref;
  Eigen::Isometry3d X_BC = b.X_BC;
  X_BC.translation() = b.p_B_mean;
  // After every block still to be taken off the platforms (a block in the
  // goal scores already; on the tower it scores more), side grasps after
  // top grasps.
  std::optional<GoalPick> best;
  for (const CubeGrasp& g : FeasibleCubeGrasps(model_, X_BC, go)) {
    if (!TopGraspClear(model_, ctx.memory, b, g.X_BE, g.q, pick_)) continue;
    const std::optional<PlacementChoice> place =
        tower.Place(g.X_BE.inverse() * X_BC, g.q, /*except=*/b.name);
    if (!place) continue;
    const double cost = 100.0 + (place->white_up ? 0.0 : 10.0) + (g.q - q_ref).norm();
    if (!best || cost < best->cost) best = GoalPick{g, false, cost};
  }
  if (best) return best;
  // The goal's far half is beyond a top grasp's reach: from the side
  // (SidePickSkill), if nothing is in its sweep, nothing stands within 35
  // mm of the block (the fingers come in fully open beside it) and the
  // block is near square to the approach (the squeeze squares it).
  for (const RememberedBlock& o : ctx.memory.blocks()) {
    if (o.name == b.name || o.place == BlockPlace::kHeld || o.place == BlockPlace::kGone) continue;
    if (InSidePickSweep(model_, b.p_B_mean, o.p_B_mean)) return std::nullopt;
    if ((o.p_B_mean - b.p_B_mean).head<2>().norm() < 0.035 &&
        o.p_B_mean.z() > b.p_B_mean.z() - 0.5 * course::kBlockEdgeM) {
      return std::nullopt;
    }
  }
  // (The tilt: the most vertical of its axes against e_z.)
  if (X_BC.linear().row(2).cwiseAbs().maxCoeff() < std::cos(10.0 * M_PI / 180.0)) {
    return std::nullopt;
  }
  SidePickSkill side(b.name, b.p_B_mean, {});
  IkOptions ik;
  ik.q_reference = q_ref;
  const IkResult at = SolveIk(model_, side.grasp(), ik);
  if (!at.exact()) return std::nullopt;
  const std::optional<PlacementChoice> place =
      tower.Place(side.grasp().inverse() * X_BC, at.solutions.front(), /*except=*/b.name);
  if (!place) return std::nullopt;
  CubeGrasp g;
  g.kind = GraspKind::kSide;
  g.X_BE = side.grasp();
  g.q = at.solutions.front();
  return GoalPick{g, true,
                  120.0 + (place->white_up ? 0.0 : 10.0) + (at.solutions.front() - q_ref).norm()};
}

}  // namespace lynxstack::control
