// The faults the fault-injection trials play through do what they say, in
// the physics: a knock throws a block off the table, the sweeper scatters
// the turntable's blocks, the rammer hits the other arm; and the trials'
// fault settings change what they should and nothing else.

#include <gtest/gtest.h>

#include <cmath>

#include "lynxstack/match/match.h"
#include "lynxstack/sim/course_sim.h"
#include "lynxstack/trials/trial_settings.h"

namespace lynxstack {
namespace {

bool OnTurntable(const BlockState& b) {
  const Eigen::Vector3d p = b.X_WB.translation();
  return std::hypot(p.x(), p.y()) <= course::kTurntableRadiusM &&
         std::abs(p.z() - (course::kTurntableTopZM + 0.5 * course::kBlockEdgeM)) < 0.005;
}

int CountOnTurntable(const std::vector<BlockState>& blocks) {
  int n = 0;
  for (const BlockState& b : blocks) n += OnTurntable(b);
  return n;
}

TEST(Knock, StrikesTheOutermostTurntableBlockOffTheTable) {
  sim::SimConfig config;
  config.seed = 4;
  config.knock.t_s = 1.0;
  sim::CourseSim world(config);
  std::string outermost;
  double r_max = -1;
  while (world.time_s() < 1.0 - 1e-9) world.Step();
  for (const BlockState& b : world.TrueBlockStates()) {
    const double r = std::hypot(b.X_WB.translation().x(), b.X_WB.translation().y());
    if (OnTurntable(b) && r > r_max) r_max = r, outermost = b.name;
  }
  ASSERT_FALSE(outermost.empty());
  const int before = CountOnTurntable(world.TrueBlockStates());
  while (world.time_s() < 3.0 - 1e-9) world.Step();
  int knocks = 0;
  for (const sim::SimEvent& e : world.events()) {
    if (e.kind != sim::SimEventKind::kKnock) continue;
    ++knocks;
    EXPECT_EQ(e.block, outermost);
    EXPECT_NEAR(e.t_s, 1.0, 1e-9);
  }
  EXPECT_EQ(knocks, 1);
  EXPECT_EQ(CountOnTurntable(world.TrueBlockStates()), before - 1);
  for (const BlockState& b : world.TrueBlockStates()) {
    if (b.name == outermost) {
      EXPECT_FALSE(OnTurntable(b));
    }
  }
}

TEST(Knock, NeverByDefault) {
  sim::SimConfig config;
  config.seed = 4;
  sim::CourseSim world(config);
  while (world.time_s() < 2.0 - 1e-9) world.Step();
  for (const sim::SimEvent& e : world.events()) EXPECT_NE(e.kind, sim::SimEventKind::kKnock);
}

match::MatchResult Play(control::PolicyKind red, control::PolicyKind blue, double duration_s) {
  match::MatchOptions o;
  o.seed = 6;
  o.duration_s = duration_s;
  o.sensing = sim::SensingConfig::Exact();
  o.red = red;
  o.blue = blue;
  return match::PlayMatch(o);
}

// Against an arm that does nothing, the sweeper alone clears blocks off the
// turntable (they all stay on it for 30 s without it).
TEST(FaultOpponents, TheSweeperScattersTheTurntable) {
  const match::MatchResult calm = Play(control::PolicyKind::kNone, control::PolicyKind::kNone, 30);
  const match::MatchResult swept =
      Play(control::PolicyKind::kNone, control::PolicyKind::kSweeper, 30);
  const int calm_on = CountOnTurntable(calm.final_blocks);
  const int swept_on = CountOnTurntable(swept.final_blocks);
  EXPECT_EQ(calm_on, course::kNumDynamicBlocks);
  EXPECT_LE(swept_on, calm_on - 2);
  EXPECT_EQ(swept.blue.guard.held(), 0);  // hostile, but in limits
  EXPECT_EQ(swept.score.blue.score, 0);
}

// The rammer hits an arm that plays at the table: the seed policy's, which
// does not look at the other arm, keeps playing and scores; the rammer's
// commands are never refused (hostile, but in limits). (The optimal
// policy's arm it never reaches: match_test.cc,
// OptimalNeverRunsIntoTheRammerAndStacksItsStatics.)
TEST(FaultOpponents, TheRammerKeepsColliding) {
  const match::MatchResult r = Play(control::PolicyKind::kSeed, control::PolicyKind::kRammer, 30);
  int contacts = 0;
  for (const sim::SimEvent& e : r.events) contacts += e.kind == sim::SimEventKind::kArmContact;
  // (A contact counts once however long it lasts; the rammer leans on.)
  EXPECT_GE(contacts, 1);
  EXPECT_GT(r.score.red.score, 0);
  EXPECT_EQ(r.red.guard.held(), 0);
  EXPECT_EQ(r.blue.guard.held(), 0);
}

TEST(TrialFaults, EachChangesWhatItNames) {
  using trials::Fault;
  for (const Fault f : {Fault::kNone, Fault::kDropouts, Fault::kLatency, Fault::kNoise,
                        Fault::kRateStep, Fault::kKnock, Fault::kSweeper, Fault::kRammer}) {
    Fault parsed;
    ASSERT_TRUE(trials::ParseFault(trials::ToString(f), &parsed));
    EXPECT_EQ(parsed, f);
    sim::SensingConfig sensing = sim::SensingConfig::Camera();
    sim::TurntableConfig turntable;
    sim::KnockConfig knock;
    trials::ApplyFault(f, trials::kRateStepInMatchS, &sensing, &turntable, &knock);
    const sim::SensingConfig camera = sim::SensingConfig::Camera();
    EXPECT_EQ(sensing.dropout_probability,
              f == Fault::kDropouts ? 0.30 : camera.dropout_probability);
    EXPECT_EQ(sensing.latency_s, f == Fault::kLatency ? 0.150 : camera.latency_s);
    EXPECT_EQ(sensing.position_noise_m, f == Fault::kNoise ? 0.005 : camera.position_noise_m);
    // At 10 s of the match (the turntable's clock includes the 1 s of
    // settling).
    EXPECT_EQ(turntable.RateAt(10.9), 0.5);
    EXPECT_EQ(turntable.RateAt(11.1), f == Fault::kRateStep ? 0.8 : 0.5);
    EXPECT_EQ(std::isinf(knock.t_s), f != Fault::kKnock);
    trials::TrialSettings s;
    s.fault = f;
    const control::PolicyKind blue = s.Opponent();
    EXPECT_EQ(blue, f == Fault::kSweeper  ? control::PolicyKind::kSweeper
                    : f == Fault::kRammer ? control::PolicyKind::kRammer
                                          : control::PolicyKind::kSeed);
    s.opponent = control::PolicyKind::kNone;
    std::string why;
    EXPECT_EQ(s.IsValid(&why), f != Fault::kSweeper && f != Fault::kRammer) << why;
  }
  trials::Fault f;
  EXPECT_FALSE(trials::ParseFault("gremlins", &f));
}

}  // namespace
}  // namespace lynxstack
