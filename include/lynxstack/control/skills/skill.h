#pragma once

// A skill is one step of a match plan (pick a static block, intercept a
// turning one, place on the tower, ...): a small state machine that the
// policy steps once per control tick. It moves the arm through ArmMotion and
// says, from observations only, whether it is still running, succeeded or
// failed (with a reason). A failed skill leads to a re-decision.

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
  // Why the skill failed (empty while running or after success).
  const std::string& failure() const { return failure_; }

 protected:
  SkillStatus Fail(std::string why) {
    failure_ = std::move(why);
    return SkillStatus::kFailed;
  }

 private:
  std::string failure_;
};

}  // namespace lynxstack::control
