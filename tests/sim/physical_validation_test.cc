// Physical validation of the simulated course world: checks that would fail
// if the physics were wrong. Each runs the default PhysicsConfig, the one
// the benchmarks and matches use.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

#include "lynxstack/core/block_randomizer.h"
#include "lynxstack/core/forward_kinematics.h"
#include "lynxstack/core/random_stream.h"
#include "sim_test_util.h"

namespace lynxstack::sim {
namespace {

using test::IkWorld;
using test::RunFor;
using test::RunUntilArrived;
using test::TopGraspPose;

// The course: settled centres at z = 10 (static A), 30 (static B), 60 mm
// (turntable), with the face that was down still down.
TEST(PhysicalValidation, BlocksSettleAtSpecHeightsAndOrientations) {
  for (const std::uint64_t seed : {1u, 2u, 3u}) {
    SimConfig config;
    config.seed = seed;
    const CourseSim sim(config);
    const std::vector<BlockState> spawned = RandomizeBlocks(seed);
    const std::vector<BlockState> settled = sim.TrueBlockStates();
    for (std::size_t i = 0; i < settled.size(); ++i) {
      const BlockIdentity id = *ParseBlockName(settled[i].name);
      double z = 0.060;
      if (id.kind == BlockKind::kStatic) z = (id.number - 1) / 2 < 2 ? 0.010 : 0.030;
      // Contact penetration of a 7.3 g block is microns; 0.5 mm is generous.
      EXPECT_NEAR(settled[i].X_WB.translation().z(), z, 0.0005) << settled[i].name;
      // Each block axis keeps its vertical component (within 1 degree).
      for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(settled[i].X_WB.linear()(2, k), spawned[i].X_WB.linear()(2, k), 0.0175)
            << settled[i].name;
      }
    }
  }
}

// The blocks are dropped from their spawn poses and land as a converged
// solve lands them: within 3 mm of where 100 solver iterations in every
// island put them. Landings are sensitive (40 and 100 iterations land them
// up to 2.5 mm apart); at the defaults 1.1 to 2.2 mm over seeds 1-6, and a
// fixed 10 iterations for uncoupled islands put them 3.8 to 6.3 mm off.
TEST(PhysicalValidation, DroppedBlocksLandWhereAConvergedSolveLandsThem) {
  for (const std::uint64_t seed : {1u, 2u, 3u}) {
    SimConfig config;
    config.seed = seed;
    SimConfig converged = config;
    converged.physics.solver_iterations = 100;
    converged.physics.uncoupled_residual_m2_per_s2 = 0.0;
    const std::vector<BlockState> landed = CourseSim(config).TrueBlockStates();
    const std::vector<BlockState> reference = CourseSim(converged).TrueBlockStates();
    for (std::size_t i = 0; i < landed.size(); ++i) {
      EXPECT_LT((landed[i].X_WB.translation() - reference[i].X_WB.translation()).norm(), 0.003)
          << "seed " << seed << " " << landed[i].name;
    }
  }
}

// The dynamic blocks ride the turntable for 60 s without sliding: radial
// drift under 2 mm, phase lag under 0.02 rad (the bounds).
TEST(PhysicalValidation, DynamicBlocksRideTheTurntableFor60s) {
  SimConfig config;
  config.seed = 4;
  CourseSim sim(config);
  const std::vector<BlockState> start = sim.TrueBlockStates();
  const double angle_start = config.turntable.AngleAt(config.settle_time_s);
  RunFor(sim, 60.0);
  const double turned = config.turntable.AngleAt(config.settle_time_s + 60.0) - angle_start;
  const std::vector<BlockState> end = sim.TrueBlockStates();
  for (std::size_t i = 0; i < end.size(); ++i) {
    if (ParseBlockName(end[i].name)->kind != BlockKind::kDynamic) continue;
    const Eigen::Vector2d p0 = start[i].X_WB.translation().head<2>();
    const Eigen::Vector2d p1 = end[i].X_WB.translation().head<2>();
    const double lag =
        std::remainder(std::atan2(p0.y(), p0.x()) + turned - std::atan2(p1.y(), p1.x()), 2 * M_PI);
    std::printf("%s: radial drift %.3f mm, phase lag %.4f rad\n", end[i].name.c_str(),
                1e3 * std::abs(p1.norm() - p0.norm()), lag);
    EXPECT_LT(std::abs(p1.norm() - p0.norm()), 0.002) << end[i].name;
    // A block at the centre has no phase; judge its drift instead.
    if (p0.norm() > 0.01) {
      EXPECT_LT(std::abs(lag), 0.02) << end[i].name;
    } else {
      EXPECT_LT((p1 - p0).norm(), 0.002) << end[i].name;
    }
    EXPECT_NEAR(end[i].X_WB.translation().z(), 0.060, 0.0005) << end[i].name;
  }
}

// A 9-block tower on the blue goal, each layer offset by up to 1 mm and
// turned by up to 3 degrees (three seeds, among them the two that drifted
// most in a search over nine), stands 60 s with sleeping disabled (the
// issue's condition) and at the defaults, sleeping allowed: the top block
// drifts under 2 mm.
TEST(PhysicalValidation, NineBlockTowerStands60sWithAndWithoutSleeping) {
  for (const bool sleeping : {false, true})
    for (const int seed : {9, 7, 2}) {
      SCOPED_TRACE("tower seed " + std::to_string(seed) + (sleeping ? ", sleeping" : ""));
      SimConfig config;
      config.physics.allow_sleeping = sleeping;
      RandomStream rng{std::uint64_t(seed)};
      const Eigen::Vector3d top = FindPlatform(PlatformKind::kGoal, Team::kBlue).top_center_W;
      std::vector<std::string> names;
      for (int n : {1, 3, 5, 7}) names.push_back(BlockName(BlockKind::kStatic, n));
      for (int n = 1; n <= 5; ++n) names.push_back(BlockName(BlockKind::kDynamic, n));
      for (int k = 0; k < 9; ++k) {
        const Eigen::Vector3d p(top.x() + rng.Uniform(-0.001, 0.001),
                                top.y() + rng.Uniform(-0.001, 0.001), top.z() + 0.010 + 0.020 * k);
        config.initial_blocks.push_back({names[k], MakePose(RotZ(rng.Uniform(-0.05, 0.05)), p)});
      }
      CourseSim sim(config);
      const Eigen::Vector3d top_start = sim.TrueBlockStates().back().X_WB.translation();
      RunFor(sim, 60.0);
      const std::vector<BlockState> end = sim.TrueBlockStates();
      std::printf("tower (seed %d%s) top drift after 60 s: %.3f mm\n", seed,
                  sleeping ? ", sleeping" : "",
                  1e3 * (end.back().X_WB.translation() - top_start).norm());
      EXPECT_LT((end.back().X_WB.translation() - top_start).norm(), 0.002);
      // Every layer still counts, white faces up: the 249 maximum.
      EXPECT_EQ(sim.Score().blue.score, 249);
    }
}

// Grasp scenario on red's static platform A: one block, the arm picks it
// from the top with the fingers across two faces (or across the diagonal,
// or with only the fingertips), lifts it 100 mm, then swings the base at
// its velocity limit.
// The block's motion in the gripper frame E after the lift: along y_E and
// z_E friction must hold it (slip); along x_E, the squeeze axis, the block
// rides with the two spring-driven fingers (compliance, not slip).
struct GraspOutcome {
  bool lifted = false;                // the block rose with the gripper (> 30 mm)
  bool held_at_end = false;           // still between the pads at the end
  double slip_max_m = 0.0;            // largest move along y_E, z_E
  double squeeze_axis_shift_m = 0.0;  // largest move along x_E
  double peak_speed_rad_per_s = 0.0;
  // At the end: the angle from the block's orientation to the nearest
  // face-aligned grip (any of the 24 cube symmetries).
  double misalignment_rad = 0.0;
  // How far the block turned in the gripper from the lift to the end.
  double rotation_slip_rad = 0.0;
  bool asleep_before_approach = false;
};

// rest_s: how long the block rests after settling before the arm moves.
GraspOutcome GraspAndSwing(double yaw_offset_rad, double height_above_centre_m,
                           double block_yaw_rad = 0.3, const PhysicsConfig& physics = {},
                           double rest_s = 0.0) {
  SimConfig config;
  config.physics = physics;
  config.sensing = SensingConfig::Exact();
  const Eigen::Vector3d block_W =
      FindPlatform(PlatformKind::kStaticA, Team::kRed).top_center_W + Eigen::Vector3d(0, 0, 0.010);
  config.initial_blocks = {{"cube_static2", MakePose(RotZ(block_yaw_rad), block_W)}};
  CourseSim sim(config);
  const double yaw = block_yaw_rad + yaw_offset_rad;
  const Eigen::Vector3d grasp_W = block_W + Eigen::Vector3d(0, 0, height_above_centre_m);
  const JointVector q_above =
      IkWorld(Team::kRed, TopGraspPose(grasp_W + Eigen::Vector3d(0, 0, 0.04), yaw));
  const JointVector q_grasp = IkWorld(Team::kRed, TopGraspPose(grasp_W, yaw));
  // Lift 100 mm and draw in 80 mm towards the base: the swing below then
  // passes over the turntable and its blocks.
  Eigen::Vector3d towards_base = X_WBase(Team::kRed).translation() - block_W;
  towards_base.z() = 0.0;
  const Eigen::Vector3d lift_W =
      grasp_W + 0.08 * towards_base.normalized() + Eigen::Vector3d(0, 0, 0.10);
  const JointVector q_lift = IkWorld(Team::kRed, TopGraspPose(lift_W, yaw));
  EXPECT_TRUE(q_above.allFinite() && q_grasp.allFinite() && q_lift.allFinite());
  RunFor(sim, rest_s);
  const bool asleep_before_approach = sim.BlocksAsleep()[0];
  sim.SetPositionInterpolated(Team::kRed, q_above, 30.0);
  RunUntilArrived(sim, Team::kRed, 0.5);
  sim.SetPositionInterpolated(Team::kRed, q_grasp, 30.0);
  RunUntilArrived(sim, Team::kRed, 0.5);
  sim.SetPositionInterpolated(Team::kRed, q_grasp, -5.0);  // the seed team's squeeze
  RunUntilArrived(sim, Team::kRed, 1.0);
  sim.SetPositionInterpolated(Team::kRed, q_lift, -5.0);
  RunUntilArrived(sim, Team::kRed, 0.5);

  const LynxModel model = LynxModel::Al5d();
  // The block's centre in the gripper frame E.
  const auto block_in_gripper = [&] {
    const Eigen::Isometry3d X_WE =
        X_WBase(Team::kRed) * EndEffectorPose(model, sim.TrueArmState(Team::kRed).q);
    return Eigen::Vector3d(X_WE.inverse() * sim.TrueBlockStates()[0].X_WB.translation());
  };
  const auto block_rotation_in_gripper = [&] {
    const Eigen::Isometry3d X_WE =
        X_WBase(Team::kRed) * EndEffectorPose(model, sim.TrueArmState(Team::kRed).q);
    return Eigen::Matrix3d(X_WE.linear().transpose() * sim.TrueBlockStates()[0].X_WB.linear());
  };
  GraspOutcome out;
  out.asleep_before_approach = asleep_before_approach;
  out.lifted = sim.TrueBlockStates()[0].X_WB.translation().z() > block_W.z() + 0.030;
  const Eigen::Vector3d held_E = block_in_gripper();
  const Eigen::Matrix3d held_R_EB = block_rotation_in_gripper();
  // Swing the base (joint 1) by 1.2 rad and back, twice, along a
  // trapezoidal set-point profile that cruises at its velocity limit
  // (3.67 rad/s, acceleration 20 rad/s^2, velocity fed forward): the motion
  // between the turntable and the goal. The course's finger gain (P = 50 N/m)
  // squeezes a 20 mm block with only about 0.5 N per finger and lets each
  // 50 g finger give under m a along its slide; direct step commands on
  // joints 1-3 together (torques saturated, joints whipped past their
  // velocity limits) slid the block 10 mm along the pads in our runs.
  JointVector q_far = q_lift;
  q_far[0] += 1.2;
  const double accel = 20.0, dt = config.control_period_s;
  for (int swing = 0; swing < 4; ++swing) {
    const JointVector from = swing % 2 == 0 ? q_lift : q_far;
    const JointVector to = swing % 2 == 0 ? q_far : q_lift;
    // Per joint: a trapezoid (or triangle) from `from` to `to`.
    std::array<double, 3> duration{};
    for (int j = 0; j < 3; ++j) {
      const double d = std::abs(to[j] - from[j]), v = model.limits[j].velocity_rad_per_s;
      duration[j] = d > v * v / accel ? d / v + v / accel : 2 * std::sqrt(d / accel);
    }
    const double t_end = *std::max_element(duration.begin(), duration.end()) + 0.3;
    for (double t = dt; t <= t_end + 1e-9; t += dt) {
      JointCommand c;
      c.q_ref = to;
      c.gripper_mm = -5.0;
      for (int j = 0; j < 3; ++j) {
        const double d = std::abs(to[j] - from[j]), sign = to[j] > from[j] ? 1.0 : -1.0;
        const double v = std::min(model.limits[j].velocity_rad_per_s, std::sqrt(d * accel));
        const double t_acc = v / accel, T = duration[j];
        double pos, vel;
        if (t < t_acc) {
          pos = 0.5 * accel * t * t, vel = accel * t;
        } else if (t < T - t_acc) {
          pos = 0.5 * accel * t_acc * t_acc + v * (t - t_acc), vel = v;
        } else if (t < T) {
          pos = d - 0.5 * accel * (T - t) * (T - t), vel = accel * (T - t);
        } else {
          pos = d, vel = 0.0;
        }
        c.q_ref[j] = from[j] + sign * pos;
        c.qd_ref[j] = sign * vel;
      }
      sim.SetCommand(Team::kRed, c);
      sim.Step();
      out.peak_speed_rad_per_s =
          std::max(out.peak_speed_rad_per_s,
                   sim.TrueArmState(Team::kRed).qd.head<3>().cwiseAbs().maxCoeff());
      const Eigen::Vector3d d = block_in_gripper() - held_E;
      out.slip_max_m = std::max(out.slip_max_m, d.tail<2>().norm());
      out.squeeze_axis_shift_m = std::max(out.squeeze_axis_shift_m, std::abs(d.x()));
    }
  }
  const Eigen::Vector3d p_E = block_in_gripper();
  {
    const Eigen::Matrix3d R_EB = block_rotation_in_gripper();
    out.rotation_slip_rad = RotationAngleBetween(held_R_EB, R_EB);
    // The nearest of the cube's 24 rotational symmetries (signed
    // permutation matrices with det +1).
    out.misalignment_rad = M_PI;
    const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
    for (const auto& perm : perms) {
      for (int signs = 0; signs < 8; ++signs) {
        Eigen::Matrix3d P = Eigen::Matrix3d::Zero();
        for (int r = 0; r < 3; ++r) P(r, perm[r]) = (signs >> r) & 1 ? -1.0 : 1.0;
        if (P.determinant() < 0) continue;
        out.misalignment_rad = std::min(out.misalignment_rad, RotationAngleBetween(P, R_EB));
      }
    }
  }
  std::printf(
      "grasp yaw offset %.2f, block yaw %.2f: slip %.2f mm, squeeze-axis shift %.2f mm, "
      "turned %.1f deg in the grip, %.1f deg from face-aligned, peak %.2f rad/s\n",
      yaw_offset_rad, block_yaw_rad, 1e3 * out.slip_max_m, 1e3 * out.squeeze_axis_shift_m,
      out.rotation_slip_rad * 180 / M_PI, out.misalignment_rad * 180 / M_PI,
      out.peak_speed_rad_per_s);
  out.held_at_end =
      std::abs(p_E.x()) < 0.015 && std::abs(p_E.y()) < 0.010 && p_E.z() > -0.035 && p_E.z() < 0.015;
  return out;
}

TEST(PhysicalValidation, SqueezedBlockStaysInTheGripperAtVelocityLimits) {
  // Twelve block yaws over [0, 1.5) rad: where the block sits relative to
  // the arm changes which pad the solver meets first and how the swing
  // loads the grip, and the slip and twist vary with it.
  for (int k = 0; k < 12; ++k) {
    const double block_yaw = 0.125 * k;
    SCOPED_TRACE("block yaw " + std::to_string(block_yaw));
    const GraspOutcome g = GraspAndSwing(0.0, 0.0, block_yaw);
    // A joint reached its velocity limit (joint 1: 3.67 rad/s; 2 %% short
    // allowed for tracking).
    EXPECT_GT(g.peak_speed_rad_per_s, 0.98 * 3.67);
    EXPECT_TRUE(g.lifted);
    EXPECT_TRUE(g.held_at_end);
    // Held: it slides less than 2 mm along the pads through the swings. Along
    // the squeeze axis the fingers give: 2 P delta = (2 m_finger + m_block) a,
    // about 6 mm at 6 m/s^2; it is recorded, not bounded.
    EXPECT_LT(g.slip_max_m, 0.002);
    // ...and turns less than 3 degrees in it, about the squeeze axis: the
    // pads' friction holds the block (DISABLED_GripOver48Yaws: median 0.66,
    // p90 1.35, at most 1.89 degrees; at most 2.05 at the previous session's
    // defaults, 2.7 in an intermediate build: the twist is sensitive to the
    // solver's row order, so the bound is not set at the lucky end; up to 5.6
    // degrees at 1 ms before the friction anchors). A 3 degree turn moves a
    // corner 0.5 mm. How well the block was aligned at the lift, a matter of
    // the grasp, is recorded.
    EXPECT_LT(g.rotation_slip_rad, 3.0 * M_PI / 180.0);
    ::testing::Test::RecordProperty("misalignment_rad", std::to_string(g.misalignment_rad));
    ::testing::Test::RecordProperty("squeeze_axis_shift_m", std::to_string(g.squeeze_axis_shift_m));
  }
}

// Velocity-level friction lets a carried block creep by about a dt^2 / 2
// each step; the friction anchors (PhysicsConfig::friction_anchors) hold it.
// Over four block yaws, anchored: at most 1.5 mm each; without anchors the
// mean slip is over 3 mm (DISABLED_GripOver48Yaws: anchored median 0.66 and
// at most 1.29 mm; without, median 6.0 and up to 8.6 mm).
TEST(PhysicalValidation, FrictionAnchorsStopTheCarriedBlockCreeping) {
  PhysicsConfig creeping_physics;
  creeping_physics.friction_anchors = false;
  double creeping_sum_m = 0.0;
  for (const double block_yaw : {0.0, 0.4, 0.8, 1.2}) {
    SCOPED_TRACE("block yaw " + std::to_string(block_yaw));
    const GraspOutcome anchored = GraspAndSwing(0.0, 0.0, block_yaw);
    const GraspOutcome creeping = GraspAndSwing(0.0, 0.0, block_yaw, creeping_physics);
    EXPECT_TRUE(anchored.held_at_end);
    EXPECT_LT(anchored.slip_max_m, 0.0015);
    creeping_sum_m += creeping.slip_max_m;
  }
  EXPECT_GT(creeping_sum_m / 4, 0.003);
}

// A block left at rest on a platform sleeps (PhysicsConfig::allow_sleeping)
// and costs no work; the arm's fingers reaching it wake it, and the grasp
// and the swings go as for an awake block.
TEST(PhysicalValidation, ARestingBlockSleepsAndTheArmWakesIt) {
  const GraspOutcome g = GraspAndSwing(0.0, 0.0, 0.3, PhysicsConfig{}, 3.0);
  EXPECT_TRUE(g.asleep_before_approach);
  EXPECT_TRUE(g.lifted);
  EXPECT_TRUE(g.held_at_end);
  EXPECT_LT(g.slip_max_m, 0.002);
  PhysicsConfig awake;
  awake.allow_sleeping = false;
  EXPECT_FALSE(GraspAndSwing(0.0, 0.0, 0.3, awake, 3.0).asleep_before_approach);
}

// The figures the two tests above quote: 48 block yaws over [0, 1.5) rad,
// with and without the friction anchors (about 10 s, so not run by default):
//   build/bin/sim_tests --gtest_also_run_disabled_tests
//     --gtest_filter='PhysicalValidation.DISABLED_GripOver48Yaws'
// It holds every anchored grip to the squeezed-block test's bounds.
TEST(PhysicalValidation, DISABLED_GripOver48Yaws) {
  for (const bool anchors : {true, false}) {
    PhysicsConfig physics;
    physics.friction_anchors = anchors;
    std::vector<double> slip_mm, turn_deg;
    const int n = 48;
    for (int k = 0; k < n; ++k) {
      const GraspOutcome g = GraspAndSwing(0.0, 0.0, 1.5 * k / n, physics);
      slip_mm.push_back(1e3 * g.slip_max_m);
      turn_deg.push_back(g.rotation_slip_rad * 180 / M_PI);
      if (anchors) {
        EXPECT_TRUE(g.held_at_end);
        EXPECT_LT(g.slip_max_m, 0.002);
        EXPECT_LT(g.rotation_slip_rad, 3.0 * M_PI / 180.0);
      }
    }
    std::sort(slip_mm.begin(), slip_mm.end());
    std::sort(turn_deg.begin(), turn_deg.end());
    std::printf(
        "%s, 48 yaws: slip median %.2f, p90 %.2f, max %.2f mm; turned median %.2f, p90 %.2f, "
        "max %.2f deg\n",
        anchors ? "anchored" : "no anchors", slip_mm[n / 2], slip_mm[n * 9 / 10], slip_mm[n - 1],
        turn_deg[n / 2], turn_deg[n * 9 / 10], turn_deg[n - 1]);
  }
}

// Friction alone holds a squeezed block, so it holds exactly when the
// pads' friction cone can carry the load. At g = -5 each pad presses about
// 0.52 N (P = 50 N/m, 10.4 mm short of its set-point), so the pair can carry
// 2 mu 0.52 N: with mu = 0.05, 0.052 N, less than the block's weight
// (0.072 N), and the block slides out of the grip as it is lifted and
// falls; with mu = 0.1, 0.104 N, more than its weight and the swings' load
// (m sqrt(g^2 + a^2) = 0.084 N at 6 m/s^2), and it is carried. The hand
// figures put the thresholds at mu = 0.069 to lift and 0.081 to carry; the
// simulator lifts from 0.075 (not at 0.070: the lift's own acceleration adds
// to g) and carries from 0.09 (not at 0.08), in steps of 0.005 and 0.01.
TEST(PhysicalValidation, TheGripHoldsExactlyWhereItsFrictionConeCarriesTheLoad) {
  PhysicsConfig slippery;
  slippery.finger_friction = 0.05;
  const GraspOutcome slips = GraspAndSwing(0.0, 0.0, 0.3, slippery);
  EXPECT_FALSE(slips.lifted);
  EXPECT_FALSE(slips.held_at_end);
  PhysicsConfig enough;
  enough.finger_friction = 0.1;
  const GraspOutcome holds = GraspAndSwing(0.0, 0.0, 0.3, enough);
  EXPECT_TRUE(holds.lifted);
  EXPECT_TRUE(holds.held_at_end);
}

// A grip across the diagonal closes the pads on two vertical edges. The
// seed report saw such a block dropped; here (the course's 0.5 N squeeze, friction
// 0.7) it jams, turned and tilted between the pads, and is carried through
// the swings. What the test holds to is the physical signature of the jam:
// the block ends more than 10 degrees from a face-aligned grip (frictionless
// pads would have turned it flat, a lost block would not be held at all).
TEST(PhysicalValidation, DiagonalGripJamsTheBlockOffAxis) {
  const GraspOutcome g = GraspAndSwing(M_PI / 4, 0.0);
  EXPECT_TRUE(g.lifted);
  EXPECT_GT(g.misalignment_rad, 10.0 * M_PI / 180.0);
  ::testing::Test::RecordProperty("held_at_end", g.held_at_end ? "true" : "false");
  ::testing::Test::RecordProperty("misalignment_rad", std::to_string(g.misalignment_rad));
}

// A fingertip grip: the gripper 14 mm above the block's centre, so the pads
// (tips 5 mm past the gripper centre) overlap its top 1 mm. The seed report
// expected such grips to fail; the physics says they hold (the pads' twist
// resistance, about mu N L / 4 = 1.4 mN m each over the 16 mm strip,
// exceeds the 0.76 mN m of gravity and swing at the centre 9 mm below;
// docs/ARCHITECTURE.md), and so does the simulator (its contact points
// along the strip resist the twist even without the pads' torsional
// friction: measured).
TEST(PhysicalValidation, FingertipGripWithOneMillimetreOfOverlapIsCarried) {
  const GraspOutcome g = GraspAndSwing(0.0, 0.014);
  EXPECT_TRUE(g.lifted);
  EXPECT_TRUE(g.held_at_end);
  EXPECT_LT(g.rotation_slip_rad, 10.0 * M_PI / 180.0);
}

// Step responses of the course's PID, direct command() steps. The base yaw
// carries no gravity load, so it must settle on its set-point; the shoulder
// carries the arm, and its I-term is clamped at 1 N m (docs/COURSE.md), so it settles
// short by the part of the gravity torque the clamp leaves to P:
// e = (tau_g - 1 N m) / 50. Measured values are recorded as test properties
// and quoted in docs/notes/architecture-history.md.
struct StepResponse {
  double rise_10_90_s = -1.0;
  double overshoot = 0.0;     // fraction of the step
  double final_error = 0.0;   // after 10 s (rad)
  double drift_last_s = 0.0;  // |q(10 s) - q(9 s)| (rad)
};

// The joint's position at every control tick over 10 s after a step of its
// set-point, from q = 0 held for 1 s.
std::vector<double> StepTrajectory(int joint, double target, const PhysicsConfig& physics) {
  SimConfig config;
  config.physics = physics;
  config.initial_blocks = {
      {"cube_static1", MakePose(Eigen::Matrix3d::Identity(), {-0.1, 0.25, 0.01})}};
  CourseSim sim(config);
  RunFor(sim, 1.0);
  std::vector<double> q{sim.TrueArmState(Team::kRed).q[joint]};
  JointCommand c;
  c.q_ref.setZero();
  c.q_ref[joint] = target;
  sim.SetCommand(Team::kRed, c);
  for (int k = 1; k <= 500; ++k) {  // 10 s
    sim.Step();
    q.push_back(sim.TrueArmState(Team::kRed).q[joint]);
  }
  return q;
}

StepResponse StepJoint(int joint, double target) {
  const std::vector<double> q = StepTrajectory(joint, target, PhysicsConfig{});
  const double dt = SimConfig{}.control_period_s;
  StepResponse r;
  double t10 = -1, t90 = -1, peak = q[0];
  const double step = target - q[0];
  for (std::size_t k = 1; k < q.size(); ++k) {
    const double t = double(k) * dt;
    if (t10 < 0 && (q[k] - q[0]) / step >= 0.1) t10 = t;
    if (t90 < 0 && (q[k] - q[0]) / step >= 0.9) t90 = t;
    peak = std::max(peak, q[k]);
  }
  r.rise_10_90_s = t90 < 0 ? -1.0 : t90 - t10;
  r.overshoot = (peak - target) / step;
  r.final_error = target - q.back();
  r.drift_last_s = std::abs(q.back() - q[q.size() - 51]);
  const std::string name = "joint" + std::to_string(joint + 1);
  ::testing::Test::RecordProperty(name + "_rise_10_90_s", std::to_string(r.rise_10_90_s));
  ::testing::Test::RecordProperty(name + "_overshoot", std::to_string(r.overshoot));
  ::testing::Test::RecordProperty(name + "_final_error_rad", std::to_string(r.final_error));
  std::printf(
      "%s step to %.2f rad: rise 10-90 %.3f s, overshoot %.1f %%, error after 10 s %.4f rad\n",
      name.c_str(), target, r.rise_10_90_s, 100 * r.overshoot, r.final_error);
  return r;
}

TEST(PhysicalValidation, BaseYawStepSettlesOnItsSetPoint) {
  const StepResponse r = StepJoint(0, 0.5);
  EXPECT_GT(r.rise_10_90_s, 0.0);
  EXPECT_LT(r.rise_10_90_s, 0.5);
  EXPECT_LT(r.overshoot, 0.10);
  EXPECT_LT(std::abs(r.final_error), 1e-3);
}

TEST(PhysicalValidation, ShoulderStepSettlesShortByTheClampedIntegral) {
  const StepResponse r = StepJoint(1, 0.3);
  EXPECT_GT(r.rise_10_90_s, 0.0);
  EXPECT_LT(r.overshoot, 0.15);
  EXPECT_LT(r.drift_last_s, 1e-4);  // settled
  // Gravity pulls the forward-leaning arm further forward (past the
  // set-point): the residual is negative and at most the full gravity
  // torque of the arm (about 2.5 N m at this pose) over P.
  EXPECT_LT(r.final_error, 0.0);
  EXPECT_GT(r.final_error, -2.5 / 50.0);
}

// The default step (4 ms) against the same laws at 0.5 ms: the largest
// difference of the joint's position over the 10 s after a step of its
// set-point, as a fraction of the step, sampled at the control ticks (the
// implicit laws are first order in the step: 1.3 % at 2 ms, 2.4 % at 4 ms,
// on the elbow). A
// light joint's saturated step runs at its velocity limit, which the
// implicit laws hold at the end of every step; the explicit rule lets it
// overshoot by (tau_max / I) dt a step, so the explicit laws at the course's
// 1 ms differ from the converged response there (joints 4 and 5: 11 and
// 19 %, printed).
TEST(PhysicalValidation, StepResponsesMatchAHalfMillisecondReference) {
  PhysicsConfig reference;
  reference.time_step_s = 0.0005;
  PhysicsConfig explicit_1ms;
  explicit_1ms.time_step_s = 0.001;
  explicit_1ms.implicit_joint_control = false;
  for (const auto& [joint, target] : {std::pair{0, 0.5}, std::pair{1, 0.3}, std::pair{2, -0.4},
                                      std::pair{3, 0.5}, std::pair{4, 0.5}}) {
    const std::vector<double> ref = StepTrajectory(joint, target, reference);
    const std::vector<double> fast = StepTrajectory(joint, target, PhysicsConfig{});
    const std::vector<double> expl = StepTrajectory(joint, target, explicit_1ms);
    double err_fast = 0.0, err_explicit = 0.0;
    for (std::size_t k = 0; k < ref.size(); ++k) {
      err_fast = std::max(err_fast, std::abs(fast[k] - ref[k]) / std::abs(target));
      err_explicit = std::max(err_explicit, std::abs(expl[k] - ref[k]) / std::abs(target));
    }
    std::printf(
        "joint%d step: largest deviation from the 0.5 ms reference %.2f %% "
        "(explicit laws at 1 ms: %.2f %%)\n",
        joint + 1, 100 * err_fast, 100 * err_explicit);
    EXPECT_LT(err_fast, 0.03) << "joint " << joint + 1;
  }
}

// Both grippers driven to the turntable's centre meet there.
TEST(PhysicalValidation, ArmsDrivenIntoEachOtherCollide) {
  SimConfig config;
  config.initial_blocks = {
      {"cube_static1", MakePose(Eigen::Matrix3d::Identity(), {-0.1, 0.25, 0.01})}};
  CourseSim sim(config);
  RunFor(sim, 0.5);
  EXPECT_FALSE(sim.IsCollided(Team::kRed));
  EXPECT_FALSE(sim.IsCollided(Team::kBlue));
  for (const Team team : {Team::kRed, Team::kBlue}) {
    const JointVector q = test::TopGraspIk(team, {0.0, 0.0, 0.12}, 0.0);
    ASSERT_TRUE(q.allFinite());
    sim.SetPositionInterpolated(team, q, 30.0);
  }
  RunUntilArrived(sim, Team::kRed, 0.2);
  EXPECT_TRUE(sim.IsCollided(Team::kRed));
  EXPECT_TRUE(sim.IsCollided(Team::kBlue));
  bool contact_event = false;
  for (const SimEvent& e : sim.events()) contact_event |= e.kind == SimEventKind::kArmContact;
  EXPECT_TRUE(contact_event);
}

}  // namespace
}  // namespace lynxstack::sim
