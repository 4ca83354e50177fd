#pragma once

// Rebuilding: a block in the own goal that is on no standing stack (a
// fallen tower's, a place that missed) is taken again and put on the
// tower, once nothing is left on the platforms. Which such block, with
// which grasp, and the goal picks' own bookkeeping.

#include <map>
#include <optional>
#include <set>
#include <string>

#include "lynxstack/control/belief/block_memory.h"
#include "lynxstack/control/policies/retry_clock.h"
#include "lynxstack/control/policies/tower_builder.h"
#include "lynxstack/control/skills/pick_skill.h"
#include "lynxstack/control/skills/skill.h"
#include "lynxstack/core/cube_grasps.h"

namespace lynxstack::control {

// A pick of a block off the goal, and its cost: it ranks after every pick
// off the platforms (a block in the goal scores already; on the tower it
// scores more), a side grasp after a top grasp.
struct GoalPick {
  CubeGrasp grasp;
  bool side = false;
  double cost = 0.0;
};

class Rebuild {
 public:
  // enabled: whether the policy rebuilds at all. pick: how a goal pick
  // comes down.
  Rebuild(const LynxModel& model, bool enabled, const PickOptions& pick);

  // The cheapest pick of b, a block in the own goal off every standing
  // stack (`standing`), that comes down clear of its neighbours (a top
  // grasp, else from the side) and has a placement on the tower; nullopt
  // if there is none, if b was tried twice in vain, or failed a moment ago.
  std::optional<GoalPick> Best(const SkillContext& ctx, const RememberedBlock& b,
                               const std::set<std::string>& standing, const TowerBuilder& tower,
                               const RetryClock& retries) const;

  // How a goal pick comes down: among a fallen tower's blocks the fingers
  // open only as far as on a turning block.
  const PickOptions& pick_options() const { return pick_; }

  // The block of the last pick decided if it was off the goal, else empty
  // (so that a pick's end counts as a rebuild's).
  void Decided(const std::string& goal_block) { target_ = goal_block; }
  bool IsTarget(const std::string& block) const { return !target_.empty() && block == target_; }
  void Failed(const std::string& block) { ++failures_[block]; }

 private:
  LynxModel model_;
  bool enabled_;
  PickOptions pick_;
  std::map<std::string, int> failures_;
  std::string target_;
};

}  // namespace lynxstack::control
