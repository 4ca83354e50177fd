#include "lynxstack/sim/course_sim.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "lynxstack/sim/arm_controller.h"
#include "lynxstack/sim/recorders.h"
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
  config.control_period_s = 0.0205;  // not a whole number of physics steps
  EXPECT_THROW(CourseSim{config}, std::invalid_argument);
  config = SimConfig{};
  config.physics.block_contact_damping_N_s_per_m = -1.0;
  EXPECT_THROW(CourseSim{config}, std::invalid_argument);
  config = SimConfig{};
  config.physics.block_contact_stiffness_N_per_m = std::nan("");
  EXPECT_THROW(CourseSim{config}, std::invalid_argument);
  config = SimConfig{};
  config.physics.uncoupled_residual_m2_per_s2 = std::nan("");
  EXPECT_THROW(CourseSim{config}, std::invalid_argument);
  config = SimConfig{};
  config.physics.sleep_linear_speed_m_per_s = -0.001;
  EXPECT_THROW(CourseSim{config}, std::invalid_argument);
  config = SimConfig{};
  config.physics.sleep_angular_speed_rad_per_s = 2.0;
  EXPECT_THROW(CourseSim{config}, std::invalid_argument);
  config = SimConfig{};
  config.initial_blocks = {{"cube_static1", {}}, {"cube_static1", {}}};
  EXPECT_THROW(CourseSim{config}, std::invalid_argument);

  config = SimConfig{};
  config.initial_blocks = {
      {"cube_static1", MakePose(Eigen::Matrix3d::Identity(), {-0.1, 0.25, 0.01})}};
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
  config.initial_blocks = {
      {"cube_static1", MakePose(Eigen::Matrix3d::Identity(), {-0.1, 0.25, 0.01})}};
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

TEST(ArmController, TheCourseInterface) {
  SimConfig config;
  config.sensing = SensingConfig::Exact();
  CourseSim sim(config);
  ArmController red(sim, Team::kRed), blue(sim, Team::kBlue);
  EXPECT_TRUE(red.set_pos({0.5, 0.1, 0.1, 0.2, 0.0, 0.0}));
  EXPECT_TRUE(blue.command({-0.2, 0.0, 0.0, 0.0, 0.0, 30.0}));
  EXPECT_FALSE(blue.command({std::nan(""), 0, 0, 0, 0, 0}));
  RunFor(sim, 2.0);
  const auto [q, qd] = red.get_state();
  EXPECT_NEAR(q[0], 0.5, 0.02);
  EXPECT_EQ(q[0], std::round(q[0] * 1000) / 1000);  // rounded to 3 decimals
  EXPECT_NEAR(q[5], 0.0, 1.0);                      // the gripper closed to g = 0
  EXPECT_NEAR(red.get_opponent_state().first[0], -0.2, 0.02);
  // Exact sensing: the latest poses are the truth, in mm.
  const CourseObjectState objects = red.get_object_state();
  ASSERT_EQ(objects.names.size(), 13u);
  std::map<std::string, Eigen::Isometry3d> truth;
  for (const BlockState& b : sim.TrueBlockStates()) truth[b.name] = b.X_WB;
  for (std::size_t i = 0; i < objects.names.size(); ++i) {
    Eigen::Matrix4d expected = truth[objects.names[i]].matrix();
    expected.topRightCorner<3, 1>() *= 1e3;
    EXPECT_TRUE(objects.poses_mm[i].isApprox(expected, 1e-12)) << objects.names[i];
  }
  // A turntable block's twist: v = omega x r, omega = 0.5 rad/s about z.
  sim.Step();
  const CourseObjectState next = red.get_object_state();
  for (std::size_t i = 0; i < next.names.size(); ++i) {
    if (next.names[i] != "cube_dynamic1") continue;
    const Eigen::Vector3d r = next.poses_mm[i].topRightCorner<3, 1>() * 1e-3;
    const Eigen::Vector3d v = Eigen::Vector3d(0, 0, 0.5).cross(Eigen::Vector3d(r.x(), r.y(), 0));
    EXPECT_NEAR((next.twists[i].head<3>() - v).norm(), 0.0, 2e-3);
    EXPECT_NEAR(next.twists[i][5], 0.5, 0.02);
  }
  EXPECT_FALSE(red.is_collided());
}

TEST(Recorders, ReplayAndSensingLogAreWellFormed) {
  SimConfig config;
  config.match_duration_s = 0.4;
  CourseSim sim(config);
  const std::string replay_path = ::testing::TempDir() + "lynxstack_replay_test.jsonl";
  const std::string log_path = ::testing::TempDir() + "lynxstack_log_test.csv";
  {
    ReplayWriter replay(replay_path, sim);
    SensingLogWriter log(log_path, config);
    replay.WriteFrame(sim);
    while (!sim.match_over()) {
      sim.Step();
      log.Write(sim.Observe(Team::kRed).blocks);
      replay.WriteFrame(sim);
    }
    replay.Finish(sim);
  }
  std::ifstream in(replay_path);
  std::string line;
  std::vector<nlohmann::json> lines;
  while (std::getline(in, line)) lines.push_back(nlohmann::json::parse(line));
  ASSERT_GE(lines.size(), 3u);
  EXPECT_EQ(lines[0]["format"], "lynxstack-replay");
  EXPECT_EQ(lines[0]["version"], ReplayWriter::kVersion);
  const std::size_t num_bodies = lines[0]["bodies"].size();
  EXPECT_EQ(num_bodies, 29u);
  int frames = 0;
  for (std::size_t i = 1; i + 1 < lines.size(); ++i) {
    if (!lines[i].contains("poses")) continue;
    ++frames;
    ASSERT_EQ(lines[i]["poses"].size(), num_bodies);
    for (const auto& pose : lines[i]["poses"]) {
      ASSERT_EQ(pose.size(), 7u);
      const double qn = std::hypot(std::hypot(pose[3].get<double>(), pose[4].get<double>()),
                                   std::hypot(pose[5].get<double>(), pose[6].get<double>()));
      EXPECT_NEAR(qn, 1.0, 1e-6);  // quaternions rounded to 1e-7
    }
    for (const char* arm : {"red", "blue"}) {
      const nlohmann::json& a = lines[i]["arms"][arm];
      ASSERT_EQ(a["q"].size(), 5u);
      ASSERT_EQ(a["q_ref"].size(), 5u);
      // Nobody commands the arms here: they track the default set-points.
      for (int j = 0; j < 5; ++j) EXPECT_EQ(a["q_ref"][j].get<double>(), 0.0);
      EXPECT_EQ(a["gripper_ref_mm"].get<double>(), 30.0);
    }
  }
  EXPECT_EQ(frames, 21);  // t = 0, 0.02, ..., 0.4
  EXPECT_TRUE(lines.back().contains("final"));

  std::ifstream log(log_path);
  int comments = 0, rows = 0;
  bool header = false, rate_comment = false;
  while (std::getline(log, line)) {
    if (line.rfind("#", 0) == 0) {
      ++comments;
      rate_comment |= line == "# true_turntable_rate_rad_per_s=0.5";
      continue;
    }
    if (!header) {
      EXPECT_EQ(line, "t,name,x,y,z,qw,qx,qy,qz");
      header = true;
      continue;
    }
    ++rows;
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), 8) << line;
  }
  EXPECT_TRUE(rate_comment);
  EXPECT_GT(comments, 3);
  // 30 Hz for 0.4 s: frames at 0, 1/30, ..., 11/30 delivered by 0.4 s (50 ms
  // latency): 11 frames of 13 blocks, less the 2 % dropped.
  EXPECT_NEAR(rows, 11 * 13, 8);
}

}  // namespace
}  // namespace lynxstack::sim
