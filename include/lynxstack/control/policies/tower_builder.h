#pragma once

// The tower the optimal policy builds: the site the next block goes on,
// moved on to the next site (belief/tower.h: TowerSitesB) when the stack
// there would no longer carry another block; the goal's other blocks, which
// a descent onto it keeps clear of; and the placements on it.

#include <Eigen/Geometry>
#include <cstddef>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "lynxstack/control/belief/block_memory.h"
#include "lynxstack/control/belief/tower.h"
#include "lynxstack/control/motion/clearance.h"
#include "lynxstack/control/skills/place_skill.h"
#include "lynxstack/control/skills/placement.h"
#include "lynxstack/control/skills/statistics.h"
#include "lynxstack/core/lynx_model.h"

namespace lynxstack::control {

struct TowerBuilderOptions {
  // Move to the next site once the stack's margin with the next block on it
  // (StackMarginM) would fall below min_stack_margin_m. Placing a block on
  // staircases of three blocks, alone or on four straight ones, toppled
  // them nearly always at 1.8 mm of margin, rarely at 2.7 and 3.5 mm (what
  // any place on a staircase risks).
  bool new_tower_when_unstable = true;
  double min_stack_margin_m = 0.002;
};

class TowerBuilder {
 public:
  // `place`: the placing the tower's descent starts from (Update raises its
  // approach over the goal's other blocks).
  TowerBuilder(const LynxModel& model, Team team, const PlaceOptions& place,
               const TowerBuilderOptions& options);

  // The tower as the memory shows it now, at the present site or the next
  // ones (each new site counted in stats.towers_started). holding: a block
  // is held (only a block still to be placed can topple the tower).
  void Update(const BlockMemory& memory, bool holding, PolicyStatistics& stats);
  // Moves on to the next site and Updates there; false if there is none.
  bool NextSite(const BlockMemory& memory, bool holding, PolicyStatistics& stats);

  // A placement on the tower of a block held at X_EC, nearest q_reference,
  // keeping clear of the goal's other blocks but `except` (the block to be
  // placed, while it still lies there).
  std::optional<PlacementChoice> Place(const Eigen::Isometry3d& X_EC,
                                       const JointVector& q_reference,
                                       const std::string& except = {}) const;

  // The goal's blocks on this tower or on another site's stack of two or
  // more (a single block at another site is a fallen tower's bottom, better
  // on top of this one).
  std::set<std::string> StandingGoalBlocks(const BlockMemory& memory) const;

  const TowerView& view() const { return view_; }
  // How to place on it: from above the goal's other blocks.
  const PlaceOptions& place_options() const { return place_options_; }

 private:
  LynxModel model_;
  Team team_;
  PlaceOptions base_place_options_;
  TowerBuilderOptions options_;
  std::size_t site_ = 0;  // in TowerSitesB
  TowerView view_;
  std::vector<Column> keep_clear_;  // the goal's blocks not on the tower
  std::vector<std::string> keep_clear_names_;
  PlaceOptions place_options_;
};

}  // namespace lynxstack::control
