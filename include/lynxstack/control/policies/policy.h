#pragma once

// A match policy: what one team's controller does with what it observes.
// Step() is called once per control tick (the course's 50 Hz) with that
// tick's Observation and returns the command for the next period. A policy
// sees nothing else: the simulator's ground truth is not reachable from an
// Observation.

#include <optional>
#include <string>

#include "lynxstack/control/skills/statistics.h"
#include "lynxstack/core/arm_io.h"
#include "lynxstack/core/course_world.h"

namespace lynxstack::control {

enum class PolicyKind {
  kNone,     // holds the start pose (still an obstacle)
  kSeed,     // the seed report's strategy (seed_policy.h)
  kOptimal,  // lynxstack's (optimal_policy.h)
  // Hostile opponents that never score (hostile_policies.h).
  kSweeper,  // sweeps the turntable
  kRammer,   // keeps driving into the other arm
  // Opponents above the blocks that never reach down or touch one: the
  // other arm's forecast's test cases (hostile_policies.h).
  kParker,   // parks its open gripper over the table's centre
  kSwinger,  // swings it slowly across the table
  kHoverer,  // moves it from spot to spot over the table
  kScript,   // a team's Python script (script_policy.h; named "script:PATH")
  // Commands handed in from outside the library, one per tick (a
  // MatchSession's Step: the Python module's Simulator). MakePolicy makes
  // none.
  kCommanded,
};

const char* ToString(PolicyKind kind);
// "none", "seed", "optimal", "sweeper", "rammer", "parker", "swinger",
// "hoverer", and "optimal-forecast" as "optimal" (its name while it was
// an alternative to the proximity veto, until 2026-12: trials files and
// scripts of then name it); false for anything else
// ("script" included: a script is named by ParsePolicyName; "commanded" is
// not a policy to name).
bool ParsePolicyKind(const std::string& text, PolicyKind* kind);

// A policy's present belief about the turntable's rate, for trials and
// replays to compare with the truth (nothing in a match reads it).
struct RateBelief {
  double omega_rad_per_s = 0.0;
  double omega_std_rad_per_s = 0.0;
};

class Policy {
 public:
  virtual ~Policy() = default;
  virtual PolicyKind kind() const = 0;
  virtual JointCommand Step(const Observation& o) = 0;
  virtual const PolicyStatistics& statistics() const = 0;
  // nullopt if the policy estimates no rate (or has no estimate yet).
  virtual std::optional<RateBelief> turntable_rate() const { return std::nullopt; }
  // The grasp point its interception plans to close on (world frame), while
  // it has such a plan.
  virtual std::optional<Eigen::Vector3d> planned_grasp_W() const { return std::nullopt; }
};

// Which blocks a policy may go for: the seed report's tests 1 and 2 (its
// Table 1) are static-only and dynamic-only runs.
enum class BlockSet { kAll, kStaticOnly, kDynamicOnly };

const char* ToString(BlockSet set);
bool ParseBlockSet(const std::string& text, BlockSet* set);

}  // namespace lynxstack::control
