// MatchSession: a commanded team is driven by exactly the commands it is
// handed (a team handed the `none` policy's command every tick plays the
// `none` policy's match, bit for bit), and Step refuses what does not fit.

#include "lynxstack/match/match_session.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "lynxstack/core/stop_request.h"

namespace lynxstack::match {
namespace {

using namespace ::lynxstack::control;

SessionOptions Options(PolicyKind red, PolicyKind blue, double duration_s) {
  SessionOptions o;
  o.match.seed = 11;
  o.match.duration_s = duration_s;
  o.match.red = red;
  o.match.blue = blue;
  return o;
}

TEST(MatchSession, ACommandedTeamPlaysTheCommandsItIsHanded) {
  // The none policy holds the default command (q = 0, gripper open).
  const MatchResult played = PlayMatch(Options(PolicyKind::kNone, PolicyKind::kOptimal, 8.0).match);
  MatchSession session(Options(PolicyKind::kCommanded, PolicyKind::kOptimal, 8.0));
  std::string why;
  int ticks = 0;
  while (!session.over()) {
    ASSERT_TRUE(session.Step(JointCommand{}, std::nullopt, &why)) << why;
    ++ticks;
  }
  EXPECT_EQ(ticks, 400);
  const MatchResult stepped = session.Finish();
  EXPECT_EQ(stepped.red.policy, PolicyKind::kCommanded);
  ASSERT_EQ(stepped.final_blocks.size(), played.final_blocks.size());
  for (std::size_t i = 0; i < played.final_blocks.size(); ++i) {
    EXPECT_EQ(stepped.final_blocks[i].X_WB.matrix(), played.final_blocks[i].X_WB.matrix())
        << played.final_blocks[i].name;
  }
  EXPECT_EQ(stepped.blue.stats.picks_succeeded, played.blue.stats.picks_succeeded);
  EXPECT_GT(played.blue.stats.picks_succeeded, 0);  // blue did something to compare
  EXPECT_EQ(stepped.score.blue.score, played.score.blue.score);
}

TEST(MatchSession, TheArmGoesWhereItIsCommanded) {
  MatchSession session(Options(PolicyKind::kCommanded, PolicyKind::kNone, 3.0));
  JointCommand c;
  c.q_ref << 0.4, 0.3, -0.3, 0.2, -0.5;
  c.gripper_mm = 10.0;
  std::string why;
  while (!session.over()) ASSERT_TRUE(session.Step(c, std::nullopt, &why)) << why;
  // The course's PID: the joints without a gravity load (the base's yaw,
  // the wrist's roll) settle on their set-points; the others short of them
  // by the gravity torque their clamped I-term leaves to P
  // (PhysicalValidation's step responses), well within a tenth of the way.
  const ArmState& red = session.observation(Team::kRed).own;
  const JointVector error = (red.q - c.q_ref).cwiseAbs();
  EXPECT_LT(error[0], 0.005) << red.q.transpose();
  EXPECT_LT(error[4], 0.005) << red.q.transpose();
  for (int j = 0; j < kNumArmJoints; ++j) EXPECT_LT(error[j], 0.1 * std::abs(c.q_ref[j])) << j;
  EXPECT_NEAR(red.gripper_mm, 10.0, 1.0);
  EXPECT_EQ(session.world().command(Team::kRed).q_ref, c.q_ref);
}

TEST(MatchSession, ObservationsAreTakenOncePerTick) {
  MatchSession session(Options(PolicyKind::kCommanded, PolicyKind::kNone, 1.0));
  std::string why;
  int samples = 0;
  while (!session.over()) {
    const Observation& first = session.observation(Team::kRed);
    const double t = first.t_s;
    const std::size_t n = first.blocks.size();
    // Asking again within the tick gives the same observation, samples and all.
    EXPECT_EQ(session.observation(Team::kRed).blocks.size(), n);
    EXPECT_EQ(session.observation(Team::kBlue).t_s, t);
    EXPECT_DOUBLE_EQ(t, session.time_s());
    samples += int(n);
    ASSERT_TRUE(session.Step(JointCommand{}, std::nullopt, &why)) << why;
  }
  // Camera sensing: 13 blocks at 30 Hz, 2 % dropped, for 1 s: about 380.
  EXPECT_GT(samples, 300);
}

TEST(MatchSession, StepRefusesWhatDoesNotFit) {
  MatchSession session(Options(PolicyKind::kCommanded, PolicyKind::kSeed, 0.04));
  std::string why;
  EXPECT_FALSE(session.Step(std::nullopt, std::nullopt, &why));
  EXPECT_NE(why.find("red is commanded"), std::string::npos) << why;
  EXPECT_FALSE(session.Step(JointCommand{}, JointCommand{}, &why));
  EXPECT_NE(why.find("blue is driven by its policy"), std::string::npos) << why;
  // A non-finite command is the guard's to hold, as a policy's is.
  JointCommand nan;
  nan.q_ref[2] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(session.Step(nan, std::nullopt, &why)) << why;
  EXPECT_TRUE(session.Step(JointCommand{}, std::nullopt, &why)) << why;
  EXPECT_TRUE(session.over());
  EXPECT_FALSE(session.Step(JointCommand{}, std::nullopt, &why));
  EXPECT_NE(why.find("the match is over"), std::string::npos) << why;
  EXPECT_EQ(session.Finish().red.guard.non_finite, 1);
  EXPECT_FALSE(session.Step(JointCommand{}, std::nullopt, &why));
  EXPECT_NE(why.find("the match was finished"), std::string::npos) << why;
  EXPECT_THROW(PlayMatch(Options(PolicyKind::kCommanded, PolicyKind::kSeed, 1.0).match),
               std::invalid_argument);
}

// Where a policy's time goes: the match times each Step from outside; the
// policy times its own Step, its tracker updates and its planner solves.
// The parts add up to the outside measure within 10 % (the rest is the
// call), and the solves by kind add up to the solves.
TEST(MatchSession, APolicysTimeSplitsIntoEstimatorPlannersAndDecisions) {
  const MatchResult r = PlayMatch(Options(PolicyKind::kOptimal, PolicyKind::kSeed, 20.0).match);
  for (const TeamResult* t : {&r.red, &r.blue}) {
    const PolicyStatistics& s = t->stats;
    ASSERT_EQ(t->controller_ms.size(), 1000u);
    ASSERT_EQ(s.step_ms.size(), 1000u);
    double outside = 0, inside = 0, estimator = 0, planners = 0;
    for (double ms : t->controller_ms) outside += ms;
    for (double ms : s.step_ms) inside += ms;
    for (double ms : s.estimator_update_ms) estimator += ms;
    for (double ms : s.planner_solve_ms) planners += ms;
    EXPECT_LE(inside, outside);
    EXPECT_GE(inside, 0.9 * outside);
    EXPECT_LE(estimator + planners, inside);
    std::size_t solves = 0;
    int failures = 0;
    for (const auto& [kind, k] : s.solves_by_kind) {
      solves += k.ms.size();
      failures += k.failures;
      EXPECT_TRUE(kind == "interception" || kind == "interception_replan" || kind == "nudge")
          << kind;
    }
    EXPECT_EQ(solves, s.planner_solve_ms.size());
    EXPECT_EQ(failures, s.planner_failures);
  }
  // Optimal tracks the table and plans interceptions; seed does neither.
  EXPECT_GT(r.red.stats.solves_by_kind.count("interception"), 0u);
  EXPECT_GT(r.red.stats.estimator_updates, 0);
  EXPECT_TRUE(r.blue.stats.planner_solve_ms.empty());
}

// Ctrl-C in the Python module: a match polls the stop request every tick.
TEST(MatchSession, PlayMatchStopsOnRequest) {
  RequestStop();
  EXPECT_THROW(PlayMatch(Options(PolicyKind::kOptimal, PolicyKind::kSeed, 60.0).match), Stopped);
  ClearStopRequest();
  EXPECT_NO_THROW(PlayMatch(Options(PolicyKind::kNone, PolicyKind::kNone, 0.1).match));
}

}  // namespace
}  // namespace lynxstack::match
