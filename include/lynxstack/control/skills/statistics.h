#pragma once

// What a policy counts during a match: attempts and successes of each skill,
// failures by kind, and the planners' and estimator's work. Wall times are
// recorded as metrics only; no decision reads them.

#include <map>
#include <string>
#include <vector>

namespace lynxstack::control {

// Planner solves of one kind: each one's wall time, and how many failed.
struct SolveStatistics {
  std::vector<double> ms;
  int failures = 0;
};

// A skill that ended: when, which, how, and why if it failed.
struct SkillRecord {
  double t_start_s = 0.0;
  double t_end_s = 0.0;
  std::string skill;
  std::string target;  // the block it was about
  bool succeeded = false;
  std::string failure;
};

struct PolicyStatistics {
  int picks_attempted = 0;  // static blocks, from a platform
  int picks_succeeded = 0;
  // Turntable blocks: approaches started (a plan, or the seed's ready pose
  // reached); of those, the ones on which the fingers closed (the rest were
  // abandoned on the way: the opponent near, the prediction gone); and the
  // ones lifted.
  int interceptions_attempted = 0;
  int interceptions_closed = 0;
  int interceptions_succeeded = 0;
  int places_attempted = 0;
  int places_succeeded = 0;
  int drops = 0;  // a held block stopped following the gripper
  int towers_toppled =
      0;  // the own towers, as sensed, lost blocks they had (not taken by the policy)
  int towers_started = 0;  // towers begun beside the first (the first would not carry more)
  int regrasps = 0;
  // Picks of a block off the own goal (not on a standing stack) to go on
  // the tower again: a rebuild. Also counted in picks_attempted.
  int goal_picks = 0;
  // Pushes of a turntable block apart from others too close to grasp it
  // (nudge.h): started (a plan) and seen to have moved the block.
  int nudges_attempted = 0;
  int nudges_succeeded = 0;
  int collisions = 0;      // backed off after is_collided
  int skill_failures = 0;  // every failed skill (each led to a re-decision)
  int estimator_updates = 0;
  int planner_failures = 0;
  int safe_holds = 0;                    // its own commands it replaced by a hold (non-finite); the
                                         // command guard counts apart (GuardStatistics)
  std::vector<double> planner_solve_ms;  // every planner solve
  // The same solves by kind (RecordSolve): "interception" (a plan from
  // scratch), "interception_replan" (warm, from the plan before), "nudge".
  std::map<std::string, SolveStatistics> solves_by_kind;
  std::vector<double> estimator_update_ms;
  // Each tick's Step as the policy timed it (estimator and planners
  // included); empty for a policy that does not time itself.
  std::vector<double> step_ms;
  // Each successful place: how far from its target the block was seen
  // after the release, horizontally (mm).
  std::vector<double> placement_error_mm;
  std::vector<SkillRecord> skills;  // in order
  // The longest time between two skills during which the policy was not
  // yielding to the opponent (SkillPolicy::YieldingToOpponent: the other
  // arm closing on every block it could take next, Race::Contested). Over 5 s is a
  // stall; the whole gap, yielding or not, is MatchSeries' longest_idle_s.
  double longest_stall_s = 0.0;
  // The same measure since the last skill ended, while no skill runs (0
  // while one does, and before the first): at the match's end, how long
  // the policy had stood still. Not a stall by itself (a policy that has
  // stacked every block has nothing to do); bench match counts it
  // (stopped_with_blocks_left) when blocks were left on the own platforms.
  double trailing_stall_s = 0.0;
};

// Counts a planner solve in planner_solve_ms, planner_failures and
// solves_by_kind[kind].
void RecordSolve(PolicyStatistics& stats, const std::string& kind, double ms, bool ok);

}  // namespace lynxstack::control
