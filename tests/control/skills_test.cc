// Each skill in isolation in the simulated course, judged by the
// simulator's truth: the block really is in the gripper, on the tower,
// where it should be.

#include <gtest/gtest.h>

#include <cmath>

#include "lynxstack/control/belief/tower.h"
#include "lynxstack/control/policies/hostile_policies.h"
#include "lynxstack/control/policies/parking.h"
#include "lynxstack/control/skills/move_skill.h"
#include "lynxstack/control/skills/place_skill.h"
#include "lynxstack/control/skills/placement.h"
#include "lynxstack/core/cube_grasps.h"
#include "lynxstack/core/forward_kinematics.h"
#include "lynxstack/core/geometry.h"
#include "lynxstack/core/inverse_kinematics.h"
#include "skill_harness.h"

namespace lynxstack::control {
namespace {

using test::FindBlock;
using test::HarnessPolicy;
using test::RunSkills;

Eigen::Isometry3d Pose(double x, double y, double z, double roll, double pitch, double yaw) {
  return MakePose(RotationFromRollPitchYaw(roll, pitch, yaw), Eigen::Vector3d(x, y, z));
}

// The truth: block `name` between red's fingers (centre within 15 mm of the
// gripper centre) and at least `min_z` up.
bool HeldAbove(const sim::CourseSim& world, const std::string& name, double min_z) {
  const std::vector<BlockState> blocks = world.TrueBlockStates();
  const BlockState* b = FindBlock(blocks, name);
  const Eigen::Vector3d p_E =
      X_WBase(Team::kRed) *
      EndEffectorPose(LynxModel::Al5d(), world.TrueArmState(Team::kRed).q).translation();
  return b != nullptr && (b->X_WB.translation() - p_E).norm() < 0.015 &&
         b->X_WB.translation().z() > min_z;
}

// The decision of the interception scenes: from t_after_s on, with the
// tracker's estimate, one interception of cube_dynamic1, the fingers open
// 18 mm (the planner's approach opening).
test::NextSkill InterceptAfter(ocp::InterceptionPlanner& planner, double t_after_s,
                               double race_refused_within_m = 0.0) {
  return [&planner, t_after_s, race_refused_within_m](
             SkillContext& ctx, int, const std::optional<HeldBlock>&) -> std::unique_ptr<Skill> {
    if (ctx.obs.t_s < t_after_s || !ctx.tracker.has_estimate()) return nullptr;
    InterceptOptions o;
    o.open_mm = 18.0;
    o.race_refused_within_m = race_refused_within_m;
    return std::make_unique<InterceptSkill>("cube_dynamic1", planner, ocp::kAllFaces, o);
  };
}

// A top pick of `name` as the optimal policy makes it: the grasp nearest the
// arm's configuration, at the block's averaged pose.
std::unique_ptr<Skill> TopPickOf(SkillContext& ctx, const std::string& name) {
  const RememberedBlock* b = ctx.memory.Find(name);
  if (b == nullptr) return nullptr;
  Eigen::Isometry3d X_BC = b->X_BC;
  X_BC.translation() = b->p_B_mean;
  CubeGraspOptions go;
  go.include_side_grasps = false;
  go.q_reference = ctx.arm.ReferenceQ(ctx.obs.t_s);
  for (const CubeGrasp& g : FeasibleCubeGrasps(ctx.arm.model(), X_BC, go)) {
    Eigen::Isometry3d hover = g.X_BE;
    hover.translation().z() += PickOptions{}.hover_height_m;
    if (!SolveIk(ctx.arm.model(), hover).exact()) continue;
    return std::make_unique<TopPickSkill>(name, g.X_BE, g.q, std::vector<Column>{});
  }
  return nullptr;
}

TEST(TopPickSkill, PicksFromEveryStaticSlotInEveryOrientationClass) {
  // Red's slots (the course's, mirrored for red), centres at rest.
  std::vector<Eigen::Vector3d> slots;
  for (const double x : {0.125, 0.075}) {
    for (const double y : {-0.275, -0.225}) slots.emplace_back(x, y, 0.010);
  }
  for (const double x : {0.025, -0.025}) {
    for (const double y : {-0.400, -0.350}) slots.emplace_back(x, y, 0.030);
  }
  // White face up, on a side, down.
  const double rolls[] = {0.0, M_PI / 2, M_PI};
  int picked = 0, reachable = 0;
  for (const Eigen::Vector3d& s : slots) {
    for (const double roll : rolls) {
      sim::SimConfig config;
      config.sensing = sim::SensingConfig::Exact();
      config.initial_blocks = {{"cube_static2", Pose(s.x(), s.y(), s.z(), roll, 0.0, 0.4)}};
      sim::CourseSim world(config);
      bool tried = false;
      HarnessPolicy policy(
          [&](SkillContext& ctx, int, const std::optional<HeldBlock>&) -> std::unique_ptr<Skill> {
            std::unique_ptr<Skill> pick = TopPickOf(ctx, "cube_static2");
            tried = pick != nullptr;
            return pick;
          },
          1, /*use_tracker=*/false);
      RunSkills(world, policy, 0.1);  // the block seen, the pick decided
      if (!tried) continue;           // no top grasp from above here
      ++reachable;
      RunSkills(world, policy, 5.0);
      ASSERT_EQ(policy.statuses().size(), 1u);
      EXPECT_EQ(policy.statuses()[0], SkillStatus::kSucceeded)
          << "slot " << s.transpose() << " roll " << roll << ": " << policy.failures()[0];
      EXPECT_TRUE(HeldAbove(world, "cube_static2", s.z() + 0.03)) << "slot " << s.transpose();
      picked += HeldAbove(world, "cube_static2", s.z() + 0.03);
    }
  }
  std::printf("top picks: %d of %d reachable cases (of 24)\n", picked, reachable);
  // Two of red's eight slots are beyond a top grasp with a hover above it
  // at most (the far corner of static A): docs/ARCHITECTURE.md.
  EXPECT_GE(reachable, 18);
  EXPECT_EQ(picked, reachable);
}

TEST(SidePickSkill, PicksBlocksBeyondTheWristsReachFromTheSide) {
  // The far corner of red's static A, where no top grasp reaches (the
  // slot (0.125, -0.275) moved outwards by the randomiser's 13 mm), at yaws
  // every 5 degrees over a quarter turn, white face up.
  int picked = 0, cases = 0, square = 0;
  for (int yaw_deg = 0; yaw_deg < 90; yaw_deg += 5) {
    ++cases;
    sim::SimConfig config;
    config.sensing = sim::SensingConfig::Exact();
    config.initial_blocks = {
        {"cube_static2", Pose(0.136, -0.286, 0.010, 0, 0, yaw_deg * M_PI / 180)}};
    sim::CourseSim world(config);
    HarnessPolicy policy(
        [&](SkillContext& ctx, int, const std::optional<HeldBlock>&) -> std::unique_ptr<Skill> {
          const RememberedBlock* b = ctx.memory.Find("cube_static2");
          if (b == nullptr) return nullptr;
          return std::make_unique<SidePickSkill>("cube_static2", b->p_B_mean,
                                                 std::vector<Column>{});
        },
        1, /*use_tracker=*/false);
    RunSkills(world, policy, 6.0);
    const bool held = HeldAbove(world, "cube_static2", 0.03);
    picked += held;
    // Its up face still up (within 10 degrees): squared up or jammed, it
    // turns only about the vertical.
    const std::vector<BlockState> blocks = world.TrueBlockStates();
    EXPECT_GT(FindBlock(blocks, "cube_static2")->X_WB.linear()(2, 2), std::cos(10 * M_PI / 180))
        << "yaw " << yaw_deg;
    if (held) {
      // Squared up in the grip: a face normal along the fingers' axis.
      const Eigen::Matrix3d R_EC =
          (X_WBase(Team::kRed) *
           EndEffectorPose(LynxModel::Al5d(), world.TrueArmState(Team::kRed).q))
              .linear()
              .transpose() *
          FindBlock(blocks, "cube_static2")->X_WB.linear();
      square += R_EC.row(0).cwiseAbs().maxCoeff() > std::cos(5 * M_PI / 180);
    }
    EXPECT_TRUE(held) << "yaw " << yaw_deg << ": " << policy.failures()[0];
  }
  // Measured: all 18 held; 10 squared up, the rest jammed turned about the
  // vertical by the squeeze on their edges (carried all the same).
  std::printf("side picks: %d of %d held, %d squared up\n", picked, cases, square);
  EXPECT_GE(square, cases / 3);
}

TEST(InterceptSkill, TakesTurningBlocksAtEveryRadiusInBothDirections) {
  int lifted = 0, cases = 0;
  for (const double rate : {0.5, -0.5}) {
    for (const double r : {0.03, 0.06, 0.09}) {
      ++cases;
      sim::SimConfig config;
      config.sensing = sim::SensingConfig::Exact();
      config.turntable.rate_rad_per_s = rate;
      // On red's side of the table, upstream of it.
      const double phase = -M_PI / 2 - 0.6 * (rate > 0 ? 1.0 : -1.0);
      config.initial_blocks = {
          {"cube_dynamic1", Pose(r * std::cos(phase), r * std::sin(phase), 0.06, 0, 0, 0.2)}};
      sim::CourseSim world(config);
      ocp::InterceptionOptions io;
      io.approach_gripper_mm = 18.0;
      ocp::InterceptionPlanner planner(LynxModel::Al5d(), io);
      // The tracker's rate within 1 % after a second of sensing.
      HarnessPolicy policy(InterceptAfter(planner, 1.0), 1, /*use_tracker=*/true);
      RunSkills(world, policy, 8.0);
      ASSERT_EQ(policy.statuses().size(), 1u) << "r " << r << " rate " << rate;
      EXPECT_EQ(policy.statuses()[0], SkillStatus::kSucceeded)
          << "r " << r << " rate " << rate << ": " << policy.failures()[0];
      const bool held = HeldAbove(world, "cube_dynamic1", 0.085);
      EXPECT_TRUE(held) << "r " << r << " rate " << rate;
      lifted += held;
    }
  }
  EXPECT_EQ(lifted, cases);
}

// Held-out 22031 (camera, red, at 10.24 s): the arm just set a block down
// on its far platform, 11 cm up, and the next block comes round the table
// towards it, 0.26 m out from the base. The one-quintic approach swings
// the base 2.3 rad, and the gripper's height bows at least 1.4 mm into the
// keep-out over the table for every approach duration: Ipopt fails. From
// 17 cm up (1 cm above InterceptOptions::raise_on_infeasible_z_m) the same
// approach clears it. Without the raise the plan fails as in the match, with it
// the block is lifted.
TEST(InterceptSkill, RaisesTheArmWhenTheApproachFromBesideTheTableIsInfeasible) {
  const LynxModel model = LynxModel::Al5d();
  const JointVector q_platform = (JointVector() << -1.244, 0.347, 0.225, -0.572, -1.571).finished();
  const double t_plan_s = 4.0, rate = 0.5;
  // Where the match's block was at its plan (world, 7.4 cm out, at 132 deg).
  const double phase = 132.0 * M_PI / 180.0 - rate * t_plan_s, r = 0.074;
  for (const double raise_z_m : {0.0, InterceptOptions{}.raise_on_infeasible_z_m}) {
    SCOPED_TRACE("raise to " + std::to_string(raise_z_m));
    sim::SimConfig config;
    config.sensing = sim::SensingConfig::Exact();
    config.turntable.rate_rad_per_s = rate;
    config.initial_blocks = {
        {"cube_dynamic1", Pose(r * std::cos(phase), r * std::sin(phase), 0.06, 0, 0, 0.3)}};
    sim::CourseSim world(config);
    ocp::InterceptionPlanner planner(model, ocp::InterceptionOptions{});
    const test::NextSkill next = [&](SkillContext& ctx, int k,
                                     const std::optional<HeldBlock>&) -> std::unique_ptr<Skill> {
      if (k == 0) return std::make_unique<MoveSkill>(q_platform, std::vector<Column>{});
      if (ctx.obs.t_s < t_plan_s) return nullptr;
      InterceptOptions o;
      o.raise_on_infeasible_z_m = raise_z_m;
      return std::make_unique<InterceptSkill>("cube_dynamic1", planner, ocp::kAllFaces, o);
    };
    HarnessPolicy policy(next, 2, /*use_tracker=*/true);
    RunSkills(world, policy, 10.0);
    ASSERT_EQ(policy.statuses().size(), 2u);
    ASSERT_EQ(policy.statuses()[0], SkillStatus::kSucceeded) << policy.failures()[0];
    if (raise_z_m == 0.0) {
      EXPECT_EQ(policy.failure_kinds()[1], SkillFailure::kNoPlan);
      // Ipopt's own failure (infeasible, or its iteration limit here), not
      // an unreachable block.
      const std::string& why = policy.failures()[1];
      EXPECT_TRUE(why.find("infeasible") != std::string::npos ||
                  why.find("iteration_limit") != std::string::npos)
          << why;
    } else {
      EXPECT_EQ(policy.statuses()[1], SkillStatus::kSucceeded) << policy.failures()[1];
      EXPECT_TRUE(HeldAbove(world, "cube_dynamic1", 0.085));
    }
  }
}

// A race given up before it starts: blue's gripper held 20 cm over the
// table's axis, red's block 5 cm out, so every grasp point is within the 8
// cm (across the table) of blue's gripper that make a race not worth
// running (the optimal policy's InterceptOptions::race_refused_within_m
// while a race is on): the plan is made, no approach starts (none
// counted), and red's gripper never comes over the table. Refused only
// within 2 cm, the same race is run (an approach started): it is the
// distance that refuses it. With blue at its start pose the interception
// lifts the block.
TEST(InterceptSkill, GivesUpARaceBeforeItStarts) {
  const LynxModel model = LynxModel::Al5d();
  struct Case {
    bool blue_over_the_table;
    double race_refused_within_m;
  };
  for (const Case c : {Case{true, 0.08}, Case{true, 0.02}, Case{false, 0.08}}) {
    const bool blue_over_the_table = c.blue_over_the_table;
    const bool refused = blue_over_the_table && c.race_refused_within_m > 0.05;
    SCOPED_TRACE(std::string(blue_over_the_table ? "blue over the table" : "blue at its start") +
                 ", refused within " + std::to_string(c.race_refused_within_m));
    sim::SimConfig config;
    config.sensing = sim::SensingConfig::Exact();
    const double phase = -M_PI / 2 - 0.6;
    config.initial_blocks = {
        {"cube_dynamic1", Pose(0.05 * std::cos(phase), 0.05 * std::sin(phase), 0.06, 0, 0, 0.2)}};
    sim::CourseSim world(config);
    JointCommand blue;
    blue.q_ref = world.TrueArmState(Team::kBlue).q;
    Eigen::Vector3d blue_target_W(0, 0, 0.0);
    if (blue_over_the_table) {
      // 20 cm over the axis, the gripper horizontal along the line from
      // blue's base (gripper down, blue reaches no higher than 15 cm there).
      blue_target_W = Eigen::Vector3d(0, 0, 0.20);
      const Eigen::Vector3d p_B = X_WBase(Team::kBlue).inverse() * blue_target_W;
      const double heading = std::atan2(p_B.y(), p_B.x());
      Eigen::Matrix3d R;
      R.col(2) = Eigen::Vector3d(std::cos(heading), std::sin(heading), 0.0);
      R.col(0) = Eigen::Vector3d::UnitZ();
      R.col(1) = R.col(2).cross(R.col(0));
      const IkResult ik = SolveIk(model, MakePose(R, p_B));
      ASSERT_TRUE(ik.exact());
      blue.q_ref = ik.solutions.front();
    }
    ocp::InterceptionOptions io;
    io.approach_gripper_mm = 18.0;
    ocp::InterceptionPlanner planner(model, io);
    // Blue has had 2 s to get there; the tracker its first second.
    HarnessPolicy policy(InterceptAfter(planner, 2.0, c.race_refused_within_m), 1,
                         /*use_tracker=*/true);
    double nearest_to_axis_m = 1.0;
    while (!policy.done() && world.time_s() < 10.0) {
      const Observation o = world.Observe(Team::kRed);
      world.Observe(Team::kBlue);
      world.SetCommand(Team::kRed, policy.Step(o));
      world.SetCommand(Team::kBlue, blue);
      world.Step();
      const Eigen::Vector3d p_E =
          X_WBase(Team::kRed) *
          EndEffectorPose(model, world.TrueArmState(Team::kRed).q).translation();
      nearest_to_axis_m = std::min(nearest_to_axis_m, p_E.head<2>().norm());
    }
    ASSERT_EQ(policy.statuses().size(), 1u);
    if (refused) {
      const Eigen::Vector3d blue_W =
          X_WBase(Team::kBlue) *
          EndEffectorPose(model, world.TrueArmState(Team::kBlue).q).translation();
      // (Held by bare set-points, without the servo's gravity terms, its
      // gripper sags about a centimetre.)
      EXPECT_LT(blue_W.head<2>().norm(), 0.02);
      EXPECT_GT(blue_W.z(), 0.17);
      EXPECT_EQ(policy.statuses()[0], SkillStatus::kFailed);
      EXPECT_NE(policy.failures()[0].find("a race not to run"), std::string::npos)
          << policy.failures()[0];
      EXPECT_EQ(policy.failure_kinds()[0], SkillFailure::kRaceRefused);
      EXPECT_EQ(policy.statistics().interceptions_attempted, 0);
      EXPECT_GT(nearest_to_axis_m, 0.15);  // the table's rim is 0.1 m out
    } else if (blue_over_the_table) {
      EXPECT_TRUE(policy.failure_kinds().empty() ||
                  policy.failure_kinds()[0] != SkillFailure::kRaceRefused)
          << policy.failures()[0];
      EXPECT_EQ(policy.statistics().interceptions_attempted, 1);
      EXPECT_LT(nearest_to_axis_m, 0.1);  // over the table
    } else {
      EXPECT_EQ(policy.statuses()[0], SkillStatus::kSucceeded) << policy.failures()[0];
      EXPECT_EQ(policy.statistics().interceptions_attempted, 1);
      EXPECT_TRUE(HeldAbove(world, "cube_dynamic1", 0.085));
    }
  }
}

// The other arm in the way, in space and time: red forecasts blue
// (OpponentOptions::forecast) and plans around its occupancy. Blue
//   at its start pose, red's block 6 cm out on the turning table: the
//   interception lifts it;
//   parked over the table's axis, its open finger tips 20 mm above the
//   blocks (the parker), red's block at the axis, under blue's hand: no
//   plan is started (other_arm_in_the_way, no approach counted), and no
//   contact. (The parker with blocks out on the table is a match's scene,
//   tests/match: the policy's retries wait for the windows.)
TEST(InterceptSkill, PlansRoundTheOtherArmsForecast) {
  const LynxModel model = LynxModel::Al5d();
  enum class Case { kBlueAtStart, kBlockUnderBlue };
  for (const Case c : {Case::kBlueAtStart, Case::kBlockUnderBlue}) {
    SCOPED_TRACE(c == Case::kBlueAtStart ? "blue at its start" : "the block under blue's hand");
    sim::SimConfig config;
    config.sensing = sim::SensingConfig::Exact();
    const double phase = -M_PI / 2 - 0.6, r = c == Case::kBlockUnderBlue ? 0.0 : 0.06;
    config.initial_blocks = {
        {"cube_dynamic1", Pose(r * std::cos(phase), r * std::sin(phase), 0.06, 0, 0, 0.2)}};
    sim::CourseSim world(config);
    ParkerPolicy parker(Team::kBlue);
    JointCommand still;
    still.q_ref = world.TrueArmState(Team::kBlue).q;
    ocp::InterceptionOptions io;
    io.approach_gripper_mm = 18.0;
    ocp::InterceptionPlanner planner(model, io);
    OpponentOptions forecast;
    forecast.forecast = true;
    // Blue has had 2 s to get there; the tracker its first second.
    HarnessPolicy policy(InterceptAfter(planner, 2.0), 1, /*use_tracker=*/true, forecast);
    while (!policy.done() && world.time_s() < 10.0) {
      const Observation o = world.Observe(Team::kRed);
      const Observation ob = world.Observe(Team::kBlue);
      world.SetCommand(Team::kRed, policy.Step(o));
      world.SetCommand(Team::kBlue, c == Case::kBlueAtStart ? still : parker.Step(ob));
      world.Step();
    }
    int contacts = 0;
    for (const sim::SimEvent& e : world.events())
      contacts += e.kind == sim::SimEventKind::kArmContact;
    EXPECT_EQ(contacts, 0);
    ASSERT_EQ(policy.statuses().size(), 1u);
    if (c == Case::kBlockUnderBlue) {
      EXPECT_EQ(policy.failure_kinds()[0], SkillFailure::kOtherArmInTheWay) << policy.failures()[0];
      EXPECT_EQ(policy.statistics().interceptions_attempted, 0);
    } else {
      EXPECT_EQ(policy.statuses()[0], SkillStatus::kSucceeded) << policy.failures()[0];
      EXPECT_TRUE(HeldAbove(world, "cube_dynamic1", 0.085));
    }
  }
}

// A tower of k blocks at red's goal (ideal poses, settled), red's block on
// static A: pick it and place it on top, k = 0..8.
TEST(PlaceSkill, PlacesOnEveryLayerOfTheTower) {
  const char* tower_names[] = {"cube_dynamic1", "cube_dynamic2", "cube_dynamic3", "cube_dynamic4",
                               "cube_dynamic5", "cube_static1",  "cube_static3",  "cube_static5"};
  const Eigen::Vector3d goal = FindPlatform(PlatformKind::kGoal, Team::kRed).top_center_W;
  for (int k = 0; k <= 8; ++k) {
    sim::SimConfig config;
    config.sensing = sim::SensingConfig::Exact();
    config.initial_blocks = {{"cube_static2", Pose(0.075, -0.225, 0.010, 0, 0, 0.3)}};
    for (int i = 0; i < k; ++i) {
      config.initial_blocks.push_back(
          {tower_names[i], Pose(goal.x(), goal.y(), goal.z() + 0.010 + 0.020 * i, 0, 0, 0)});
    }
    sim::CourseSim world(config);
    const std::vector<BlockState> before = world.TrueBlockStates();
    HarnessPolicy policy(
        [&](SkillContext& ctx, int n,
            const std::optional<HeldBlock>& held) -> std::unique_ptr<Skill> {
          if (n == 0) return TopPickOf(ctx, "cube_static2");
          if (!held) return nullptr;
          const TowerView tower = ViewTower(ctx.memory, GoalCenterB(Team::kRed).head<2>());
          const PlaceOptions po;
          const std::optional<PlacementChoice> c = ChoosePlacement(
              ctx.arm.model(), held->X_EC, tower.next_B, po.release_gap_m, po.approach_height_m,
              ctx.arm.ReferenceQ(ctx.obs.t_s), GoalCenterB(Team::kRed));
          if (!c) return nullptr;
          std::vector<Column> columns;
          for (const RememberedBlock& b : ctx.memory.blocks()) {
            if (b.place == BlockPlace::kOwnGoal)
              columns.push_back(BlockColumn(b.X_BC.translation(), 0.01));
          }
          return std::make_unique<PlaceSkill>(*held, tower.next_B, c->R_BE, c->stacking_grip,
                                              columns);
        },
        2, /*use_tracker=*/false);
    RunSkills(world, policy, 10.0);
    ASSERT_EQ(policy.statuses().size(), 2u) << "layer " << k + 1;
    EXPECT_EQ(policy.statuses()[1], SkillStatus::kSucceeded)
        << "layer " << k + 1 << ": " << policy.failures()[1];
    for (int settle = 0; settle < 25; ++settle) world.Step();
    const std::vector<BlockState> after = world.TrueBlockStates();
    const Eigen::Vector3d p = FindBlock(after, "cube_static2")->X_WB.translation();
    // On the tower: one layer up, within 4 mm of its axis.
    EXPECT_NEAR(p.z(), goal.z() + 0.010 + 0.020 * k, 0.002) << "layer " << k + 1;
    EXPECT_LT((p - goal).head<2>().norm(), 0.004) << "layer " << k + 1;
    for (int i = 0; i < k; ++i) {
      const double moved = (FindBlock(after, tower_names[i])->X_WB.translation() -
                            FindBlock(before, tower_names[i])->X_WB.translation())
                               .norm();
      EXPECT_LT(moved, 0.002) << tower_names[i] << " of a " << k << "-block tower";
    }
  }
}

// A block white face down, to go on top of a one-block tower: set down with
// the stacking grip (a quarter turn: the white face goes to a side, facing
// away from the base), taken again with +y_E at it, placed in the stacking
// grip: white face up. (White face up, the quarter turn points it at the
// base, and the grasp that would take it again needs q5 = pi/2, past the
// wrist's 1.5 rad: such a block keeps its face where it is.)
TEST(Regrasp, TurnsTheWhiteFaceUpThroughAPlatform) {
  const Eigen::Vector3d goal = FindPlatform(PlatformKind::kGoal, Team::kRed).top_center_W;
  sim::SimConfig config;
  config.sensing = sim::SensingConfig::Exact();
  config.initial_blocks = {{"cube_dynamic1", Pose(0.075, -0.225, 0.010, M_PI, 0, 0.3)},
                           {"cube_static1", Pose(goal.x(), goal.y(), goal.z() + 0.010, 0, 0, 0)}};
  sim::CourseSim world(config);
  const PlaceOptions po;
  bool parked_white_side = false, placed_white_up = false;
  HarnessPolicy policy(
      [&](SkillContext& ctx, int n,
          const std::optional<HeldBlock>& held) -> std::unique_ptr<Skill> {
        const TowerView tower = ViewTower(ctx.memory, GoalCenterB(Team::kRed).head<2>());
        if (n == 0) return TopPickOf(ctx, "cube_dynamic1");
        if (n == 1) {
          if (!held) return nullptr;
          // On the tower it could not be white up ...
          const std::optional<PlacementChoice> direct = ChoosePlacement(
              ctx.arm.model(), held->X_EC, tower.next_B, po.release_gap_m, po.approach_height_m,
              ctx.arm.ReferenceQ(ctx.obs.t_s), GoalCenterB(Team::kRed));
          EXPECT_TRUE(direct && !direct->white_up);
          const std::optional<ParkingChoice> spot =
              ChooseParking(ctx.arm.model(), held->X_EC, ctx.memory, "cube_dynamic1",
                            ctx.arm.ReferenceQ(ctx.obs.t_s), po);
          if (!spot) return nullptr;
          parked_white_side = spot->white_side;
          PlaceOptions down = po;
          down.expected_place = spot->platform == PlatformKind::kStaticA ? BlockPlace::kOwnStaticA
                                                                         : BlockPlace::kOwnStaticB;
          return std::make_unique<PlaceSkill>(*held, spot->p_B, spot->R_BE, spot->stacking_grip,
                                              std::vector<Column>{}, down);
        }
        if (n == 2) {
          // ... from the platform, the grasp whose placement is white up.
          const RememberedBlock* b = ctx.memory.Find("cube_dynamic1");
          Eigen::Isometry3d X_BC = b->X_BC;
          X_BC.translation() = b->p_B_mean;
          CubeGraspOptions go;
          go.include_side_grasps = false;
          for (const CubeGrasp& g : FeasibleCubeGrasps(ctx.arm.model(), X_BC, go)) {
            const std::optional<PlacementChoice> c = ChoosePlacement(
                ctx.arm.model(), Eigen::Isometry3d(g.X_BE.inverse() * X_BC), tower.next_B,
                po.release_gap_m, po.approach_height_m, g.q, GoalCenterB(Team::kRed));
            if (c && c->white_up)
              return std::make_unique<TopPickSkill>("cube_dynamic1", g.X_BE, g.q,
                                                    std::vector<Column>{});
          }
          return nullptr;
        }
        if (!held) return nullptr;
        const std::optional<PlacementChoice> c = ChoosePlacement(
            ctx.arm.model(), held->X_EC, tower.next_B, po.release_gap_m, po.approach_height_m,
            ctx.arm.ReferenceQ(ctx.obs.t_s), GoalCenterB(Team::kRed));
        if (!c) return nullptr;
        placed_white_up = c->white_up;
        std::vector<Column> columns = {
            BlockColumn(ctx.memory.X_BW() * (goal + Eigen::Vector3d(0, 0, 0.01)), 0.01)};
        return std::make_unique<PlaceSkill>(*held, tower.next_B, c->R_BE, c->stacking_grip,
                                            columns);
      },
      4, /*use_tracker=*/false);
  RunSkills(world, policy, 20.0);
  ASSERT_EQ(policy.statuses().size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(policy.statuses()[k], SkillStatus::kSucceeded)
        << "skill " << k << ": " << policy.failures()[k];
  }
  EXPECT_TRUE(parked_white_side);
  EXPECT_TRUE(placed_white_up);
  for (int settle = 0; settle < 25; ++settle) world.Step();
  const std::vector<BlockState> blocks = world.TrueBlockStates();
  const BlockState* b = FindBlock(blocks, "cube_dynamic1");
  EXPECT_GT(b->X_WB.linear()(2, 2), 0.9);  // the referee's side bonus
  EXPECT_NEAR(b->X_WB.translation().z(), goal.z() + 0.030, 0.002);
  EXPECT_EQ(world.Score().red.side_bonus_sum, 2);  // the base block's, white up, and this one
}

// A skill that sweeps the gripper through a point (a knock): the arm moves
// there by a joint quintic, nothing kept clear.
class SweepThrough final : public Skill {
 public:
  explicit SweepThrough(const Eigen::Isometry3d& X_BE) : X_BE_(X_BE) {}
  const char* name() const override { return "sweep"; }
  SkillStatus Step(SkillContext& ctx) override {
    if (!started_) {
      started_ = true;
      IkOptions ik;
      ik.q_reference = ctx.arm.ReferenceQ(ctx.obs.t_s);
      const IkResult r = SolveIk(ctx.arm.model(), X_BE_, ik);
      if (!r.has_solution()) return Fail(SkillFailure::kOutOfReach, "out of reach");
      ctx.arm.MoveTo(ctx.obs.t_s, r.solutions.front());
    }
    return ctx.arm.Done(ctx.obs.t_s + 1.0) ? SkillStatus::kSucceeded : SkillStatus::kRunning;
  }

 private:
  Eigen::Isometry3d X_BE_;
  bool started_ = false;
};

TEST(SkillPolicy, CountsATowerThatFalls) {
  const Eigen::Vector3d goal = FindPlatform(PlatformKind::kGoal, Team::kRed).top_center_W;
  const auto run = [&](bool knock) {
    sim::SimConfig config;
    config.sensing = sim::SensingConfig::Exact();
    const char* names[] = {"cube_dynamic1", "cube_dynamic2", "cube_dynamic3", "cube_dynamic4",
                           "cube_dynamic5"};
    for (int i = 0; i < 5; ++i) {
      config.initial_blocks.push_back(
          {names[i], Pose(goal.x(), goal.y(), goal.z() + 0.010 + 0.020 * i, 0, 0, 0)});
    }
    sim::CourseSim world(config);
    // Gripper down through the tower's third block, from its side.
    const Eigen::Vector3d p_B =
        X_WBase(Team::kRed).inverse() * (goal + Eigen::Vector3d(0, 0, 0.055));
    HarnessPolicy policy(
        [&](SkillContext& ctx, int, const std::optional<HeldBlock>&) -> std::unique_ptr<Skill> {
          if (ctx.obs.t_s < 0.5) return nullptr;
          return std::make_unique<SweepThrough>(
              MakePose(TopGraspRotation(0.3), knock ? p_B : p_B + Eigen::Vector3d(0.1, 0.15, 0.1)));
        },
        1, /*use_tracker=*/false);
    RunSkills(world, policy, 4.0);
    for (int k = 0; k < 100; ++k) {  // 2 s: a fall is counted once it has lasted 0.5 s
      const Observation o = world.Observe(Team::kRed);
      world.SetCommand(Team::kRed, policy.Step(o));
      world.Step();
    }
    return std::make_pair(policy.statistics().towers_toppled, world.Score().red.num_blocks);
  };
  const auto [untouched, blocks_untouched] = run(false);
  EXPECT_EQ(untouched, 0);
  EXPECT_EQ(blocks_untouched, 5);
  const auto [knocked, blocks_knocked] = run(true);
  EXPECT_EQ(knocked, 1);  // one fall, however many ticks it shrinks over
  EXPECT_LT(blocks_knocked, 5);
}

TEST(TopPickSkill, DetectsABlockThatSlipsFromAGripTooWeakToLiftIt) {
  sim::SimConfig config;
  config.sensing = sim::SensingConfig::Exact();
  config.physics.finger_friction = 0.05;  // cannot carry 7.3 g at this squeeze (tests/sim)
  config.initial_blocks = {{"cube_static2", Pose(0.075, -0.225, 0.010, 0, 0, 0.3)}};
  sim::CourseSim world(config);
  HarnessPolicy policy(
      [&](SkillContext& ctx, int, const std::optional<HeldBlock>&) {
        return TopPickOf(ctx, "cube_static2");
      },
      1, /*use_tracker=*/false);
  RunSkills(world, policy, 5.0);
  ASSERT_EQ(policy.statuses().size(), 1u);
  EXPECT_EQ(policy.statuses()[0], SkillStatus::kFailed);
  EXPECT_EQ(policy.failures()[0], "the block is not in the gripper after the lift");
  EXPECT_EQ(policy.failure_kinds()[0], SkillFailure::kNotHeld);
  EXPECT_FALSE(HeldAbove(world, "cube_static2", 0.03));
}

TEST(PlaceSkill, DetectsThatTheBlockIsNoLongerHeld) {
  // Picked, then let go above its platform before the place starts: the
  // place sees it is not in the gripper and says so.
  sim::SimConfig config;
  config.sensing = sim::SensingConfig::Exact();
  config.initial_blocks = {{"cube_static2", Pose(0.075, -0.225, 0.010, 0, 0, 0.3)}};
  sim::CourseSim world(config);
  HarnessPolicy policy(
      [&](SkillContext& ctx, int n,
          const std::optional<HeldBlock>& held) -> std::unique_ptr<Skill> {
        if (n == 0) return TopPickOf(ctx, "cube_static2");
        ctx.arm.set_gripper_mm(30.0);
        if (ctx.obs.t_s < 4.0 || !held) return nullptr;  // it falls back to its plate
        return std::make_unique<PlaceSkill>(*held,
                                            GoalCenterB(Team::kRed) + Eigen::Vector3d(0, 0, 0.01),
                                            TopGraspRotation(0.0), false, std::vector<Column>{});
      },
      2, /*use_tracker=*/false);
  RunSkills(world, policy, 8.0);
  ASSERT_EQ(policy.statuses().size(), 2u);
  EXPECT_EQ(policy.statuses()[0], SkillStatus::kSucceeded);
  EXPECT_EQ(policy.statuses()[1], SkillStatus::kFailed);
  EXPECT_EQ(policy.failures()[1], "dropped on the way to the tower");
}

}  // namespace
}  // namespace lynxstack::control
