#pragma once

// lynxstack's policy: the turntable tracker's predictions, Ipopt's
// interception plans, placements on the measured top of the tower with the
// grip that turns the white face up, and a choice of the next block by the
// points it adds per second of work. docs/ARCHITECTURE.md, "The match
// controller", says how it decides.
//
// Its parts, each in a file of its own: the tower it builds
// (tower_builder.h), rebuilding from the goal (rebuild.h), the race for the
// turntable (race.h), what failed and when (retry_clock.h), statics or
// turntable blocks first (match_plan.h), where a block is set down
// (parking.h), and whether a pick comes down clear (pick_clearance.h). This
// class holds what it is doing and decides the next skill
// (optimal_policy.cc: the flow; optimal_decisions.cc: each choice).

#include <Eigen/Geometry>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "lynxstack/control/policies/optimal_options.h"
#include "lynxstack/control/policies/race.h"
#include "lynxstack/control/policies/rebuild.h"
#include "lynxstack/control/policies/retry_clock.h"
#include "lynxstack/control/policies/skill_policy.h"
#include "lynxstack/control/policies/tower_builder.h"
#include "lynxstack/control/skills/nudge.h"
#include "lynxstack/control/skills/place_skill.h"
#include "lynxstack/ocp/interception.h"
#include "lynxstack/ocp/point_to_point.h"

namespace lynxstack::control {

class OptimalPolicy final : public SkillPolicy {
 public:
  explicit OptimalPolicy(Team team, const OptimalPolicyOptions& options = {});
  ~OptimalPolicy() override;
  PolicyKind kind() const override { return PolicyKind::kOptimal; }

 private:
  // What a skill was decided for: what Finished does when it ends.
  enum class Task {
    kOther,      // a move or a retreat: nothing
    kPick,       // a block off a platform or the goal, from above
    kSidePick,   // ... from the side
    kIntercept,  // a turntable block
    kNudge,      // turntable blocks pushed apart
    kPlace,      // the held block on the tower
    kPark,       // the held block set down on an own platform
  };
  // A skill and its task; none: hold still this tick.
  struct Job {
    std::unique_ptr<Skill> skill;
    Task task = Task::kOther;
    Eigen::Vector3d p_B_park = Eigen::Vector3d::Zero();  // kPark: where the block goes
    explicit operator bool() const { return skill != nullptr; }
  };

  std::unique_ptr<Skill> Decide(SkillContext& ctx) override;
  void Finished(Skill& skill, SkillStatus status, SkillContext& ctx) override;
  bool YieldingToOpponent() const override { return yielding_; }

  // optimal_policy.cc: the flow of a decision.
  Job DecideJob(SkillContext& ctx);
  // Whether the other arm's forecast occupancy (when it reaches the table)
  // comes within idle_clearance_m of the own arm held where it is.
  bool InTheOtherArmsWay(const SkillContext& ctx) const;
  // With a block in hand: set it down in a race or for a regrasp, else
  // place it on the tower.
  Job DecideHolding(SkillContext& ctx);
  // Statics or turntable blocks first, by the points expected at the end
  // (match_plan.h), given the pick there is and the turntable blocks left.
  Job DecideStaticsOrTurntable(SkillContext& ctx, Job pick, int dynamics);
  void PickEnded(const Skill& skill, Task task, SkillStatus status, SkillContext& ctx);
  void InterceptEnded(const Skill& skill, SkillStatus status, SkillContext& ctx);
  void PlaceEnded(const Skill& skill, Task task, SkillStatus status, SkillContext& ctx);

  // optimal_decisions.cc: each choice.
  // parked_in_race: the parked blocks too while the turntable is contested.
  // Moves to the next tower site while blocks can be taken but not placed.
  Job DecidePick(SkillContext& ctx, bool parked_in_race = false);
  // On the present tower; no_placement: some block could be taken but not
  // placed there.
  Job DecidePickForTower(SkillContext& ctx, bool parked_in_race, bool* no_placement);
  Job DecidePlace(SkillContext& ctx);
  Job DecideIntercept(SkillContext& ctx);
  // Whether blue holds this tick before an interception it is about to
  // start, to see whether the other arm sets off for the table
  // (OptimalPolicyOptions::blue_gives_way_s).
  bool GivingWay(const SkillContext& ctx, bool about_to_start);
  Job MoveToReady(SkillContext& ctx);
  // A set-down on the own platforms; white_side_only: only where the block
  // can be taken again to go on the tower white face up (a regrasp).
  Job DecidePark(SkillContext& ctx, bool white_side_only = false);
  // The turntable's blocks the tracker does not follow (yet), where the
  // table has carried them since they were last seen.
  std::vector<TableBlock> UntrackedTableBlocks(const SkillContext& ctx) const;
  // Whether a regrasp, with reserve_s of the time left kept for other
  // work, fits in what is left of the match.
  bool RegraspAffordable(const SkillContext& ctx, double reserve_s = 0.0) const;
  int TurntableBlocksLeft(const SkillContext& ctx) const;
  // The faces whose grasp turns the block's white face up under the
  // stacking grip (kAllFaces if none can).
  unsigned WhiteFaceMask(const SkillContext& ctx, const std::string& block) const;

  // Whether the other arm plays for the turntable's blocks: once it has
  // come down to them or to its own statics, or taken one.
  bool PlaysForTheTable(const SkillContext& ctx) const;
  // Whether the first decision still waits to see whether it does.
  bool WatchingTheOtherArm(const SkillContext& ctx) const;

  OptimalPolicyOptions options_;
  PlaceOptions place_options_;
  std::unique_ptr<ocp::InterceptionPlanner> planner_;
  // Carries planned round the other arm (place_skill.h).
  std::unique_ptr<ocp::PointToPointPlanner> carry_planner_;
  TowerBuilder tower_;
  Rebuild rebuild_;
  Race race_;
  RetryClock retries_;  // picks, interceptions and nudges that failed
  // The running skill's task (and, for a park, its spot).
  Task task_ = Task::kOther;
  Eigen::Vector3d p_B_park_ = Eigen::Vector3d::Zero();
  std::optional<HeldBlock> holding_;
  bool held_from_side_ = false;  // holding_ came from a side pick
  int place_failures_ = 0;       // of the block held
  int statics_reachable_ = 0;    // own statics with a top grasp, at the last decision
  bool retreat_ = false;         // back off before the next decision
  bool at_ready_ = false;        // moved to wait over the table
  // This tick's DecideIntercept found no block to go for while a turntable
  // block was within the opponent's reach.
  bool yielding_ = false;
  double look_from_s_ = std::numeric_limits<double>::quiet_NaN();  // GivingWay's look began
  double look_last_s_ = -1e9;                                      // and was last called
  std::map<std::string, int> drops_of_;                            // blocks let go unplaced
  std::map<std::string, int> plan_failures_in_a_row_;              // interception plans, per block
  std::set<std::string> parked_;     // blocks set down on the own platforms to take again
  std::set<std::string> regrasped_;  // ... for their white faces (once each)
  std::vector<Eigen::Vector3d> failed_parking_B_;  // spots where a set-down failed
};

}  // namespace lynxstack::control
