#pragma once

// A skill is one step of a match plan (pick a static block, intercept a
// turning one, place on the tower, ...): a small state machine that the
// policy steps once per control tick. It moves the arm through ArmMotion and
// says, from observations only, whether it is still running, succeeded or
// failed, and why: a kind the policy decides by (SkillFailure) and a detail
// in words, with its numbers, that the statistics and replays record. A
// failed skill leads to a re-decision.

#include <Eigen/Core>
#include <optional>
#include <string>

#include "lynxstack/control/belief/arm_history.h"
#include "lynxstack/control/belief/block_memory.h"
#include "lynxstack/control/belief/opponent.h"
#include "lynxstack/control/motion/arm_motion.h"
#include "lynxstack/control/skills/statistics.h"
#include "lynxstack/core/arm_io.h"
#include "lynxstack/estimators/turntable_tracker.h"

namespace lynxstack::control {

enum class SkillStatus { kRunning, kSucceeded, kFailed };

const char* ToString(SkillStatus status);

// Why a skill failed.
enum class SkillFailure {
  kNone,              // it has not failed
  kBlockUnseen,       // the block was never seen, or the tracker lost it
  kBlockMoved,        // the block is not where the skill needs it (off its platform, its
                      // prediction moved)
  kOutOfReach,        // a pose the skill needs has no inverse kinematics
  kNoMove,            // no clear or straight move to where it goes
  kNoPlan,            // the planner found no trajectory (interception, nudge)
  kOpponentAhead,     // the opponent's hand is where the skill would go: given up
  kRaceRefused,       // the opponent's gripper is at the grasp: a race not to run
  kBackedOff,         // the opponent's arm came close, or touched: abandoned, backing off
  kOtherArmInTheWay,  // the other arm's forecast leaves no clear plan now: wait
  kNotHeld,           // the block is not in the gripper (after a lift, on the way)
  kMisplaced,         // the block is not where it was put
  kUnknownPhase,      // the state machine reached no phase it knows (a bug)
};

const char* ToString(SkillFailure failure);

// What a skill sees and drives during one tick.
struct SkillContext {
  const Observation& obs;
  const BlockMemory& memory;
  const ArmHistory& history;
  const estimators::TurntableTracker& tracker;
  const OpponentView& opponent;
  ArmMotion& arm;
  PolicyStatistics& stats;
};

class Skill {
 public:
  virtual ~Skill() = default;
  virtual const char* name() const = 0;
  virtual SkillStatus Step(SkillContext& ctx) = 0;
  // The block the skill is about (empty if none).
  virtual std::string target() const { return {}; }
  // The grasp point the skill plans to close on (base frame), for replays'
  // overlays; nullopt for skills that do not plan one, or before a plan.
  virtual std::optional<Eigen::Vector3d> planned_grasp_B() const { return std::nullopt; }
  // The block the skill took, once it succeeded at taking one (a pick, an
  // interception); nullptr otherwise.
  virtual const HeldBlock* taken() const { return nullptr; }
  // Whether it let go of the block it carried (a place, also one that
  // failed after opening the gripper).
  virtual bool released() const { return false; }
  // Why the skill failed: kNone while running or after success, and the
  // detail (empty then).
  SkillFailure failure() const { return failure_; }
  const std::string& failure_detail() const { return failure_detail_; }

 protected:
  SkillStatus Fail(SkillFailure kind, std::string detail) {
    failure_ = kind;
    failure_detail_ = std::move(detail);
    return SkillStatus::kFailed;
  }

 private:
  SkillFailure failure_ = SkillFailure::kNone;
  std::string failure_detail_;
};

}  // namespace lynxstack::control
