#include "lynxstack/control/skills/skill.h"

namespace lynxstack::control {

const char* ToString(SkillStatus status) {
  switch (status) {
    case SkillStatus::kRunning:
      return "running";
    case SkillStatus::kSucceeded:
      return "succeeded";
    case SkillStatus::kFailed:
      return "failed";
  }
  return "unknown";
}

const char* ToString(SkillFailure failure) {
  switch (failure) {
    case SkillFailure::kNone:
      return "none";
    case SkillFailure::kBlockUnseen:
      return "block_unseen";
    case SkillFailure::kBlockMoved:
      return "block_moved";
    case SkillFailure::kOutOfReach:
      return "out_of_reach";
    case SkillFailure::kNoMove:
      return "no_move";
    case SkillFailure::kNoPlan:
      return "no_plan";
    case SkillFailure::kOpponentAhead:
      return "opponent_ahead";
    case SkillFailure::kRaceRefused:
      return "race_refused";
    case SkillFailure::kBackedOff:
      return "backed_off";
    case SkillFailure::kOtherArmInTheWay:
      return "other_arm_in_the_way";
    case SkillFailure::kNotHeld:
      return "not_held";
    case SkillFailure::kMisplaced:
      return "misplaced";
    case SkillFailure::kUnknownPhase:
      return "unknown_phase";
  }
  return "unknown";
}

}  // namespace lynxstack::control
