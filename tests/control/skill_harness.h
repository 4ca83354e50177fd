#pragma once

// Runs skills one after another on red's arm in a simulated world, with
// everything a policy keeps (SkillPolicy): the tests' way to exercise one
// skill in isolation, judged from the simulator's truth afterwards.

#include <functional>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "lynxstack/control/policies/skill_policy.h"
#include "lynxstack/control/skills/intercept_skill.h"
#include "lynxstack/control/skills/pick_skill.h"
#include "lynxstack/sim/course_sim.h"

namespace lynxstack::control {

// gtest prints a failure kind by its name.
inline void PrintTo(SkillFailure failure, std::ostream* os) { *os << ToString(failure); }

}  // namespace lynxstack::control

namespace lynxstack::control::test {

// Called when the previous skill has ended (k skills so far; the block the
// last pick or interception holds, if it succeeded); returns the next
// skill, or nullptr to wait a tick.
using NextSkill = std::function<std::unique_ptr<Skill>(SkillContext&, int k,
                                                       const std::optional<HeldBlock>& held)>;

class HarnessPolicy final : public SkillPolicy {
 public:
  // Runs `count` skills.
  HarnessPolicy(NextSkill next, int count, bool use_tracker, const OpponentOptions& opponent = {})
      : SkillPolicy(Team::kRed, ServoOptions{}, use_tracker, {}, opponent),
        next_(std::move(next)),
        count_(count) {}
  PolicyKind kind() const override { return PolicyKind::kOptimal; }
  bool done() const { return int(statuses_.size()) >= count_; }
  const std::vector<SkillStatus>& statuses() const { return statuses_; }
  // Why each failed: the detail (empty for a success) and the kind.
  const std::vector<std::string>& failures() const { return failures_; }
  const std::vector<SkillFailure>& failure_kinds() const { return failure_kinds_; }

 private:
  std::unique_ptr<Skill> Decide(SkillContext& ctx) override {
    if (done()) return nullptr;
    return next_(ctx, int(statuses_.size()), held_);
  }
  void Finished(Skill& skill, SkillStatus status, SkillContext&) override {
    statuses_.push_back(status);
    failures_.push_back(skill.failure_detail());
    failure_kinds_.push_back(skill.failure());
    held_.reset();
    if (skill.taken() != nullptr) held_ = *skill.taken();
  }

  NextSkill next_;
  int count_;
  std::optional<HeldBlock> held_;
  std::vector<SkillStatus> statuses_;
  std::vector<std::string> failures_;
  std::vector<SkillFailure> failure_kinds_;
};

// Steps the world with red driven by `policy` (blue holds still) until the
// policy is done or `timeout_s` of match time has passed.
inline void RunSkills(sim::CourseSim& world, HarnessPolicy& policy, double timeout_s) {
  while (!policy.done() && !world.match_over() && world.time_s() < timeout_s) {
    const Observation o = world.Observe(Team::kRed);
    world.Observe(Team::kBlue);
    world.SetCommand(Team::kRed, policy.Step(o));
    world.Step();
  }
}

inline const BlockState* FindBlock(const std::vector<BlockState>& blocks, const std::string& name) {
  for (const BlockState& b : blocks) {
    if (b.name == name) return &b;
  }
  return nullptr;
}
// Not on a temporary (world.TrueBlockStates()): the pointer would dangle
// (AddressSanitizer found three such uses). Keep the states in a variable.
const BlockState* FindBlock(std::vector<BlockState>&& blocks, const std::string& name) = delete;

}  // namespace lynxstack::control::test
