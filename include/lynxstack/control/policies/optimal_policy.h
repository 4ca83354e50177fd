#pragma once

// lynxstack's policy: the turntable tracker's predictions, Ipopt's
// interception plans, placements on the measured top of the tower with the
// grip that turns the white face up, and a choice of the next block by the
// points it adds per second of work. docs/ARCHITECTURE.md, "The match
// controller", says how it decides.

#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "lynxstack/control/belief/tower.h"
#include "lynxstack/control/policies/skill_policy.h"
#include "lynxstack/control/skills/nudge_skill.h"
#include "lynxstack/control/skills/pick_skill.h"
#include "lynxstack/control/skills/place_skill.h"
#include "lynxstack/control/skills/placement.h"
#include "lynxstack/core/cube_grasps.h"
#include "lynxstack/ocp/interception.h"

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
  // The decision's model of the match (match_plan.h): its length, the
  // measured times of a static and a dynamic cycle (pick and place), and how
  // far from the opponent's arm a turntable block must be to be chosen.
  double match_duration_s = 60.0;
  double static_cycle_s = 2.8;
  double dynamic_cycle_s = 3.8;
  // A turntable block is left alone while the opponent's hand is coming
  // down (below opponent_reach_z_m) within this of it, horizontally.
  double opponent_clearance_m = 0.10;
  double opponent_reach_z_m = 0.16;
  // ... and while the opponent's gripper is within this of it horizontally
  // (InterceptOptions::opponent_race_m, which says what it was measured on).
  double opponent_race_m = 0.08;
  double race_retry_s = 0.5;                 // a block refused so is tried again after this
  double opponent_value_per_dynamic = 20.0;  // MatchPlanInputs
  double opponent_watch_s = 0.1;             // the first decision waits this long
  // While the opponent races for the turntable's blocks, set the ones taken
  // down on the own platforms (parking.h) and stack them when it is empty.
  bool park_when_contested = true;
  double race_wait_s = 1.0;  // waiting for a turntable block before a static cycle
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
  // The next tower (tower.h's sites) once the stack's margin with the next
  // block on it (StackMarginM) would fall below this. Measured by placing a
  // block on staircases of three blocks, alone or on four straight ones
  // (8 placements each): at 1.8 mm of margin 1 and 8 of 8 toppled, at 2.7
  // and 3.5 mm 1 and 0 or 1 of 8 (what any place on a staircase risks).
  bool new_tower_when_unstable = true;
  double min_stack_margin_m = 0.002;
  // A block in the own goal that is on no standing stack (a fallen tower's,
  // a place that missed) is taken again and put on the tower, once nothing
  // is left on the platforms: a rebuild.
  bool rebuild_from_goal = true;
  // Turntable blocks none of which has a face the open fingers can come
  // down on clear of the others (a cluster) are pushed apart (nudge.h).
  bool nudge_clusters = true;
  NudgeSkillOptions nudge;
};

class OptimalPolicy final : public SkillPolicy {
 public:
  explicit OptimalPolicy(Team team, const OptimalPolicyOptions& options = {});
  ~OptimalPolicy() override;
  PolicyKind kind() const override { return PolicyKind::kOptimal; }

 private:
  std::unique_ptr<Skill> Decide(SkillContext& ctx) override;
  void Finished(Skill& skill, SkillStatus status, SkillContext& ctx) override;
  bool YieldingToOpponent() const override { return yielding_; }

  // The tower the next block goes on (tower_), moved to the next site when
  // the present one would no longer carry it; and a placement on it.
  void UpdateTower(const SkillContext& ctx);
  // (Keeping clear of the goal's other blocks but `except`: the block to
  // be placed, while it still lies there.)
  std::optional<PlacementChoice> PlaceOnTower(const Eigen::Isometry3d& X_EC,
                                              const JointVector& q_reference,
                                              const std::string& except = {}) const;
  // The next tower site (and UpdateTower there); false if there is none.
  bool NextTowerSite(const SkillContext& ctx);
  // parked_in_race: the parked blocks too while the turntable is contested.
  // Moves to the next tower site while blocks can be taken but not placed.
  std::unique_ptr<Skill> DecidePick(SkillContext& ctx, bool parked_in_race = false);
  // On the present tower; no_placement: some block could be taken but not
  // placed there.
  std::unique_ptr<Skill> DecidePickForTower(SkillContext& ctx, bool parked_in_race,
                                            bool* no_placement);
  std::unique_ptr<Skill> DecidePlace(SkillContext& ctx);
  std::unique_ptr<Skill> DecideIntercept(SkillContext& ctx);
  // The turntable's blocks the tracker does not follow (yet), where the
  // table has carried them since they were last seen.
  std::vector<TableBlock> UntrackedTableBlocks(const SkillContext& ctx) const;
  // A turntable block the opponent is at: its hand coming down within
  // opponent_clearance_m, or its gripper within opponent_race_m.
  bool Contested(const SkillContext& ctx, const RememberedBlock& b) const;
  std::unique_ptr<Skill> MoveToReady(SkillContext& ctx);
  // A set-down on the own platforms; white_side_only: only where the block
  // can be taken again to go on the tower white face up (a regrasp).
  std::unique_ptr<Skill> DecidePark(SkillContext& ctx, bool white_side_only = false);
  // The opponent plays and the turntable still has blocks: a race.
  bool RaceOn(const SkillContext& ctx) const;
  // ... with reserve_s of the time left kept for other work.
  bool RegraspAffordable(const SkillContext& ctx, double reserve_s = 0.0) const;
  int TurntableBlocksLeft(const SkillContext& ctx) const;
  PickOptions GoalPickOptions() const;
  // The goal's blocks on tower_ or on another site's stack of two or more.
  std::set<std::string> StandingGoalBlocks(const SkillContext& ctx) const;
  // The cheapest pick of b, a block in the own goal off every standing
  // stack, that comes down clear of its neighbours (a top grasp, else from
  // the side) and has a placement on the tower; its cost ranks it after
  // every pick off the platforms.
  struct GoalPick {
    CubeGrasp grasp;
    bool side = false;
    double cost = 0.0;
  };
  std::optional<GoalPick> BestGoalPick(const SkillContext& ctx, const RememberedBlock& b,
                                       const std::set<std::string>& standing) const;
  // The faces whose grasp turns the block's white face up under the
  // stacking grip (kAllFaces if none can).
  unsigned WhiteFaceMask(const SkillContext& ctx, const std::string& block) const;

  OptimalPolicyOptions options_;
  PlaceOptions place_options_;
  std::unique_ptr<ocp::InterceptionPlanner> planner_;
  std::optional<HeldBlock> holding_;
  bool held_from_side_ = false;  // holding_ came from a side pick
  std::size_t tower_site_ = 0;   // in TowerSitesB
  TowerView tower_;
  std::vector<Column> tower_keep_clear_;  // the goal's blocks not on tower_
  std::vector<std::string> tower_keep_clear_names_;
  PlaceOptions tower_place_options_;  // placing on it: from above those
  int place_failures_ = 0;            // of the block held
  int statics_reachable_ = 0;         // own statics with a top grasp, at the last decision
  bool retreat_ = false;              // back off before the next decision
  bool at_ready_ = false;             // moved to wait over the table
  double race_wait_since_s_ = -1.0;
  // This tick's DecideIntercept found no block to go for while a turntable
  // block was within the opponent's reach.
  bool yielding_ = false;
  // Blocks whose pick failed, and when: not tried again for a while.
  std::map<std::string, double> failed_at_s_;
  std::map<std::string, int> drops_of_;  // blocks let go unplaced
  std::map<std::string, int> goal_pick_failures_;
  std::map<std::string, int> plan_failures_in_a_row_;  // interception plans, per block
  std::string goal_pick_target_;     // the block of the last pick decided, if a rebuild's
  std::set<std::string> parked_;     // blocks set down on the own platforms to take again
  std::set<std::string> regrasped_;  // ... for their white faces (once each)
  std::vector<Eigen::Vector3d> failed_parking_B_;  // spots where a set-down failed
};

}  // namespace lynxstack::control
