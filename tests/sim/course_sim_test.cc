#include "lynxstack/sim/course_sim.h"

#include <cmath>
#include <map>

#include <gtest/gtest.h>

#include "sim_test_util.h"

namespace lynxstack::sim {
namespace {

using test::RunFor;

// A short scripted session: both arms move (one towards the turntable), a
// few seconds pass; returns everything observable.
struct Trace {
  std::vector<BlockState> blocks;
  ArmState red, blue;
  std::vector<BlockSample> samples;
};

Trace RunScript(const SimConfig& config) {
  CourseSim sim(config);
  Trace trace;
  JointVector q;
  q << 0.785, 0.4, 0.2, 0.9, 0.3;
  sim.SetPositionInterpolated(Team::kRed, q, 10.0);
  JointCommand c;
  c.q_ref << -0.3, 0.2, -0.2, 0.5, -1.0;
  c.gripper_mm = 0.0;
  sim.SetCommand(Team::kBlue, c);
  for (int k = 0; k < 150; ++k) {
    sim.Step();
    for (const BlockSample& s : sim.Observe(Team::kRed).blocks) trace.samples.push_back(s);
  }
  trace.blocks = sim.TrueBlockStates();
  trace.red = sim.TrueArmState(Team::kRed);
  trace.blue = sim.TrueArmState(Team::kBlue);
  return trace;
}

TEST(CourseSim, SameConfigSameTrajectoriesBitForBit) {
  SimConfig config;
  config.seed = 11;
  const Trace a = RunScript(config), b = RunScript(config);
  ASSERT_EQ(a.blocks.size(), b.blocks.size());
  for (std::size_t i = 0; i < a.blocks.size(); ++i) {
    EXPECT_TRUE(a.blocks[i].X_WB.matrix() == b.blocks[i].X_WB.matrix()) << a.blocks[i].name;
  }
  EXPECT_TRUE(a.red.q == b.red.q && a.red.qd == b.red.qd && a.blue.q == b.blue.q);
  EXPECT_EQ(a.red.gripper_mm, b.red.gripper_mm);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (std::size_t i = 0; i < a.samples.size(); ++i) {
    EXPECT_EQ(a.samples[i].name, b.samples[i].name);
    EXPECT_EQ(a.samples[i].capture_time_s, b.samples[i].capture_time_s);
    EXPECT_TRUE(a.samples[i].X_WB.matrix() == b.samples[i].X_WB.matrix());
  }
  // A different seed gives a different world.
  config.seed = 12;
  const Trace c = RunScript(config);
  EXPECT_FALSE(c.blocks[0].X_WB.matrix() == a.blocks[0].X_WB.matrix());
}

TEST(CourseSim, ExactSensingIsTheTruthAtEveryTick) {
  SimConfig config;
  config.sensing = SensingConfig::Exact();
  CourseSim sim(config);
  EXPECT_EQ(sim.Observe(Team::kBlue).blocks.size(), 13u);  // the frame at t = 0
  for (int k = 0; k < 10; ++k) {
    sim.Step();
    const Observation o = sim.Observe(Team::kBlue);
    const std::vector<BlockState> truth = sim.TrueBlockStates();
    ASSERT_EQ(o.blocks.size(), truth.size());
    for (std::size_t i = 0; i < truth.size(); ++i) {
      EXPECT_EQ(o.blocks[i].name, truth[i].name);
      EXPECT_NEAR(o.blocks[i].capture_time_s, o.t_s, 1e-9);
      EXPECT_TRUE(o.blocks[i].X_WB.matrix() == truth[i].X_WB.matrix());
    }
  }
}

// Camera preset: 30 Hz, 50 ms latency, 1 mm / 1 degree noise, 2 % dropouts,
// measured on the static blocks (which do not move).
TEST(CourseSim, CameraSensingHasItsRateLatencyNoiseAndDropouts) {
  SimConfig config;
  config.seed = 5;
  CourseSim sim(config);
  const std::vector<BlockState> truth = sim.TrueBlockStates();
  std::map<std::string, Eigen::Isometry3d> true_pose;
  for (const BlockState& b : truth) true_pose[b.name] = b.X_WB;
  int samples = 0;
  double sum_sq = 0.0, sum_yaw_sq = 0.0;
  int static_samples = 0;
  double max_latency = 0.0, min_latency = 1.0;
  const double seconds = 20.0;
  for (int k = 0; k < int(seconds / config.control_period_s); ++k) {
    sim.Step();
    const Observation o = sim.Observe(Team::kRed);
    for (const BlockSample& s : o.blocks) {
      ++samples;
      max_latency = std::max(max_latency, o.t_s - s.capture_time_s);
      min_latency = std::min(min_latency, o.t_s - s.capture_time_s);
      if (ParseBlockName(s.name)->kind != BlockKind::kStatic) continue;
      ++static_samples;
      const Eigen::Isometry3d& X = true_pose[s.name];
      sum_sq += (s.X_WB.translation() - X.translation()).squaredNorm();
      const Eigen::Matrix3d dR = s.X_WB.linear() * X.linear().transpose();
      const double yaw = std::atan2(dR(1, 0), dR(0, 0));
      sum_yaw_sq += yaw * yaw;
    }
  }
  // Frames: 30 Hz over 20 s (minus those still in flight), 13 blocks, 98 %.
  const double expected = (seconds - 0.05) * 30.0 * 13 * 0.98;
  EXPECT_NEAR(samples, expected, 0.03 * expected);
  // Delivered 50 ms after capture, seen at the next 20 ms tick.
  EXPECT_GE(min_latency, 0.05 - 1e-9);
  EXPECT_LE(max_latency, 0.05 + 0.02 + 1e-9);
  // Per-axis sigma 1 mm: E|dp|^2 = 3 sigma^2; relative standard error of a
  // variance from n samples is sqrt(2 / n) ~ 1 % here.
  EXPECT_NEAR(std::sqrt(sum_sq / (3.0 * static_samples)), 0.001, 0.00005);
  EXPECT_NEAR(std::sqrt(sum_yaw_sq / static_samples), M_PI / 180.0, 0.05 * M_PI / 180.0);
}

TEST(CourseSim, RejectsInvalidConfigAndNonFiniteCommands) {
  SimConfig config;
  config.physics.time_step_s = 0.0;
  EXPECT_THROW(CourseSim{config}, std::invalid_argument);
  config = SimConfig{};
  config.control_period_s = 0.0205;  // not a whole number of 1 ms steps
  EXPECT_THROW(CourseSim{config}, std::invalid_argument);
  config = SimConfig{};
  config.initial_blocks = {{"cube_static1", {}}, {"cube_static1", {}}};
  EXPECT_THROW(CourseSim{config}, std::invalid_argument);

  config = SimConfig{};
  config.initial_blocks = {{"cube_static1", MakePose(Eigen::Matrix3d::Identity(), {-0.1, 0.25, 0.01})}};
  CourseSim sim(config);
  JointCommand bad;
  bad.q_ref[2] = std::nan("");
  EXPECT_FALSE(sim.SetCommand(Team::kRed, bad));
  EXPECT_FALSE(sim.SetPositionInterpolated(Team::kRed, bad.q_ref, 0.0));
  EXPECT_TRUE(sim.command(Team::kRed).q_ref.allFinite());
  RunFor(sim, 0.2);
  EXPECT_TRUE(sim.TrueArmState(Team::kRed).q.allFinite());
}

TEST(CourseSim, SetPosInterpolatesLikeTheCourse) {
  SimConfig config;
  config.initial_blocks = {{"cube_static1", MakePose(Eigen::Matrix3d::Identity(), {-0.1, 0.25, 0.01})}};
  CourseSim sim(config);
  JointVector q = JointVector::Zero();
  q[0] = 1.0;  // from about 0: ceil(80 * 1.0) = 80 way-points, one per tick
  sim.SetPositionInterpolated(Team::kRed, q, 30.0);
  int ticks = 0;
  while (sim.Interpolating(Team::kRed)) {
    sim.Step();
    ++ticks;
  }
  EXPECT_EQ(ticks, 80);
  EXPECT_NEAR(sim.command(Team::kRed).q_ref[0], 1.0, 1e-12);
  // Targets beyond the limits are clamped.
  q[0] = 2.0;
  sim.SetPositionInterpolated(Team::kRed, q, 30.0);
  while (sim.Interpolating(Team::kRed)) sim.Step();
  EXPECT_DOUBLE_EQ(sim.command(Team::kRed).q_ref[0], 1.4);
}

TEST(CourseSim, MatchClockAndBodies) {
  SimConfig config;
  config.match_duration_s = 0.5;
  CourseSim sim(config);
  EXPECT_DOUBLE_EQ(sim.time_s(), 0.0);
  int ticks = 0;
  while (!sim.match_over()) {
    sim.Step();
    ++ticks;
  }
  EXPECT_EQ(ticks, 25);
  EXPECT_NEAR(sim.time_s(), 0.5, 1e-12);
  // 13 blocks + 2 arms x (base, 5 links, 2 fingers).
  EXPECT_EQ(sim.BodyPoses().size(), 13u + 16u);
  EXPECT_EQ(sim.Score().winner, Winner::kTie);
}

}  // namespace
}  // namespace lynxstack::sim
