#include "lynxstack/control/policies/tower_builder.h"

#include <algorithm>
#include <limits>

#include "lynxstack/control/motion/grasp_geometry.h"
#include "lynxstack/core/course_world.h"

namespace lynxstack::control {

TowerBuilder::TowerBuilder(const LynxModel& model, Team team, const PlaceOptions& place,
                           const TowerBuilderOptions& options)
    : model_(model),
      team_(team),
      base_place_options_(place),
      options_(options),
      place_options_(place) {}

void TowerBuilder::Update(const BlockMemory& memory, bool holding, PolicyStatistics& stats) {
  const std::vector<Eigen::Vector2d> sites = TowerSitesB(team_);
  // Only a block still to be placed can topple the tower.
  bool block_left = holding;
  for (const RememberedBlock& b : memory.blocks()) {
    block_left |= b.place == BlockPlace::kTurntable ||
                  ((b.place == BlockPlace::kOwnStaticA || b.place == BlockPlace::kOwnStaticB) &&
                   (b.kind == BlockKind::kDynamic || b.owner == team_));
  }
  for (;;) {
    view_ = ViewTower(memory, sites[site_], 0.5, 0.003, TowerSiteRadiusM(site_));
    // Would the stack, with the next block where it would go (turned as
    // the top one: only the top interface sees its footprint), still
    // stand? Else the next tower.
    std::vector<Eigen::Isometry3d> with_next = view_.X_BC;
    Eigen::Isometry3d X_next = with_next.empty() ? Eigen::Isometry3d::Identity() : with_next.back();
    X_next.translation() = view_.next_B;
    with_next.push_back(X_next);
    if (!block_left || site_ + 1 >= sites.size() || !options_.new_tower_when_unstable ||
        StackMarginM(with_next) >= options_.min_stack_margin_m) {
      break;
    }
    ++site_;
    ++stats.towers_started;
  }
  // The goal's other blocks (the tower before) are the descent's
  // keep-outs; the descent starts above them, so that the move to its start
  // has nothing of them in the way.
  keep_clear_.clear();
  keep_clear_names_.clear();
  place_options_ = base_place_options_;
  double top_z = -std::numeric_limits<double>::infinity();
  for (const RememberedBlock& b : memory.blocks()) {
    if (b.place != BlockPlace::kOwnGoal ||
        std::find(view_.blocks.begin(), view_.blocks.end(), b.name) != view_.blocks.end()) {
      continue;
    }
    keep_clear_.push_back(BlockColumn(b.p_B_mean, base_place_options_.clearance_margin_m));
    keep_clear_names_.push_back(b.name);
    top_z = std::max(top_z, keep_clear_.back().top_z_m);
  }
  // The held block's bottom (half an edge below its centre) a margin and
  // a centimetre above the tops; the descent as fast as the usual one.
  const double approach = top_z + base_place_options_.clearance_margin_m + 0.01 +
                          0.5 * course::kBlockEdgeM - view_.next_B.z();
  if (approach > base_place_options_.approach_height_m) {
    place_options_.approach_height_m = approach;
    place_options_.descend_duration_s *= approach / base_place_options_.approach_height_m;
  }
}

bool TowerBuilder::NextSite(const BlockMemory& memory, bool holding, PolicyStatistics& stats) {
  if (site_ + 1 >= TowerSitesB(team_).size()) return false;
  ++site_;
  ++stats.towers_started;
  Update(memory, holding, stats);
  return true;
}

std::optional<PlacementChoice> TowerBuilder::Place(const Eigen::Isometry3d& X_EC,
                                                   const JointVector& q_reference,
                                                   const std::string& except) const {
  std::vector<Column> keep_clear;
  for (std::size_t k = 0; k < keep_clear_.size(); ++k) {
    if (keep_clear_names_[k] != except) keep_clear.push_back(keep_clear_[k]);
  }
  // The block square on the one below (placement.h, kAlignedSquareYawRad);
  // the first one square to the radial line from the base, where the
  // stacking grip (the only one that reaches above the third layer) holds
  // the blocks above it.
  const double square_yaw_rad = view_.X_BC.empty()
                                    ? SquareYawRad(StackingGripRotation(view_.next_B))
                                    : SquareYawRad(view_.X_BC.back().linear());
  return ChoosePlacement(model_, X_EC, view_.next_B, place_options_.release_gap_m,
                         place_options_.approach_height_m, q_reference, GoalCenterB(team_),
                         keep_clear, square_yaw_rad);
}

std::set<std::string> TowerBuilder::StandingGoalBlocks(const BlockMemory& memory) const {
  std::set<std::string> standing(view_.blocks.begin(), view_.blocks.end());
  const std::vector<Eigen::Vector2d> sites = TowerSitesB(team_);
  for (std::size_t s = 0; s < sites.size(); ++s) {
    if (s == site_) continue;
    const TowerView v = ViewTower(memory, sites[s], 0.5, 0.003, TowerSiteRadiusM(s));
    if (v.blocks.size() >= 2) standing.insert(v.blocks.begin(), v.blocks.end());
  }
  return standing;
}

}  // namespace lynxstack::control
