// SkillPolicy's stall accounting (PolicyStatistics::longest_stall_s): the
// time between two skills, less the ticks the policy yields to the
// opponent, against a scripted policy whose idle spans and yields are known.

#include "lynxstack/control/policies/skill_policy.h"

#include <gtest/gtest.h>

#include <memory>
#include <utility>
#include <vector>

namespace lynxstack::control {
namespace {

// Succeeds on its second step.
class TwoTickSkill : public Skill {
 public:
  const char* name() const override { return "two_ticks"; }
  SkillStatus Step(SkillContext&) override {
    return ++steps_ == 2 ? SkillStatus::kSucceeded : SkillStatus::kRunning;
  }

 private:
  int steps_ = 0;
};

struct Span {
  double from_s, to_s;
};

// Idle (Decide returns nothing) inside `idle` spans, yielding inside
// `yield` spans; a two-tick skill whenever it is not idle.
class ScriptedPolicy : public SkillPolicy {
 public:
  ScriptedPolicy(std::vector<Span> idle, std::vector<Span> yield)
      : SkillPolicy(Team::kRed, ServoOptions{}, /*use_tracker=*/false),
        idle_(std::move(idle)),
        yield_(std::move(yield)) {}
  PolicyKind kind() const override { return PolicyKind::kNone; }

 protected:
  std::unique_ptr<Skill> Decide(SkillContext& ctx) override {
    const double t = ctx.obs.t_s;
    yielding_ = In(yield_, t);
    if (In(idle_, t)) return nullptr;
    return std::make_unique<TwoTickSkill>();
  }
  void Finished(Skill&, SkillStatus, SkillContext&) override {}
  bool YieldingToOpponent() const override { return yielding_; }

 private:
  static bool In(const std::vector<Span>& spans, double t) {
    for (const Span& s : spans) {
      if (t >= s.from_s - 1e-9 && t < s.to_s - 1e-9) return true;
    }
    return false;
  }
  std::vector<Span> idle_, yield_;
  bool yielding_ = false;
};

// 50 Hz for duration_s; returns red's statistics.
PolicyStatistics Play(ScriptedPolicy& policy, double duration_s) {
  for (int k = 0; k * 0.02 < duration_s - 1e-9; ++k) {
    Observation o;
    o.t_s = 0.02 * k;
    policy.Step(o);
  }
  return policy.statistics();
}

double LongestGap(const PolicyStatistics& s) {
  double gap = 0.0;
  for (std::size_t k = 1; k < s.skills.size(); ++k) {
    gap = std::max(gap, s.skills[k].t_start_s - s.skills[k - 1].t_end_s);
  }
  return gap;
}

// Ticks are 20 ms; a gap is measured from the tick a skill ended to the
// tick the next began, so the spans come out within a tick.
constexpr double kTick = 0.02 + 1e-9;

TEST(SkillPolicy, AnIdleSpanBetweenSkillsIsAStall) {
  ScriptedPolicy p({{1.0, 7.0}}, {});
  const PolicyStatistics s = Play(p, 10.0);
  EXPECT_NEAR(LongestGap(s), 6.0, kTick);
  EXPECT_NEAR(s.longest_stall_s, LongestGap(s), 1e-9);
}

TEST(SkillPolicy, YieldingToTheOpponentIsNotAStall) {
  ScriptedPolicy all({{1.0, 7.0}}, {{1.0, 7.0}});
  const PolicyStatistics s = Play(all, 10.0);
  EXPECT_NEAR(LongestGap(s), 6.0, kTick);
  EXPECT_EQ(s.longest_stall_s, 0.0);
  // Half of it yielding: the other half is the stall.
  ScriptedPolicy half({{1.0, 7.0}}, {{1.0, 4.0}});
  EXPECT_NEAR(Play(half, 10.0).longest_stall_s, 3.0, kTick);
  // Two spans: the longer one.
  ScriptedPolicy two({{1.0, 3.0}, {4.0, 8.5}}, {{5.0, 6.0}});
  EXPECT_NEAR(Play(two, 10.0).longest_stall_s, 3.5, kTick);
}

TEST(SkillPolicy, IdleBeforeTheFirstOrAfterTheLastSkillIsNotAStall) {
  ScriptedPolicy before({{0.0, 6.0}}, {});
  EXPECT_EQ(Play(before, 7.0).longest_stall_s, 0.0);
  ScriptedPolicy after({{1.0, 20.0}}, {});
  EXPECT_EQ(Play(after, 10.0).longest_stall_s, 0.0);
}

// What the stall measure leaves out, stillness after the last skill, is
// kept apart: from the last skill's end, less the ticks yielding; 0 while
// a skill runs and before the first.
TEST(SkillPolicy, TheStillnessAfterTheLastSkillIsKeptApart) {
  ScriptedPolicy after({{1.0, 20.0}}, {});
  const PolicyStatistics s = Play(after, 10.0);
  EXPECT_NEAR(s.trailing_stall_s, 10.0 - 0.02 - s.skills.back().t_end_s, kTick);
  EXPECT_NEAR(s.trailing_stall_s, 9.0, 2 * kTick);
  ScriptedPolicy yielding({{1.0, 20.0}}, {{4.0, 6.0}});
  EXPECT_NEAR(Play(yielding, 10.0).trailing_stall_s, 7.0, 2 * kTick);
  ScriptedPolicy busy({}, {});
  EXPECT_EQ(Play(busy, 10.0).trailing_stall_s, 0.0);
  ScriptedPolicy never({{0.0, 20.0}}, {});
  EXPECT_EQ(Play(never, 10.0).trailing_stall_s, 0.0);
}

}  // namespace
}  // namespace lynxstack::control
