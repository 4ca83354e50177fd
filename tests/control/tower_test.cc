// The tower's geometry: the stack's stability margin against analytic
// values, invariants and Bullet's physics; the tower sites on the goal
// plate; placements whose descent keeps clear of another tower.

#include "lynxstack/control/belief/tower.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "lynxstack/control/motion/clearance.h"
#include "lynxstack/control/policies/optimal_policy.h"
#include "lynxstack/control/policies/skill_policy.h"
#include "lynxstack/control/skills/placement.h"
#include "lynxstack/core/geometry.h"
#include "lynxstack/core/inverse_kinematics.h"
#include "lynxstack/sim/course_sim.h"
#include "skill_harness.h"

namespace lynxstack::control {
namespace {

constexpr double kEdge = course::kBlockEdgeM;

// n blocks on the plate, each offset step_m along `direction` (horizontal,
// unit) from the one below, all turned `yaw` about the vertical.
std::vector<Eigen::Isometry3d> Staircase(
    int n, double step_m, const Eigen::Vector3d& direction = Eigen::Vector3d::UnitX(),
    double yaw = 0.0) {
  std::vector<Eigen::Isometry3d> X;
  for (int k = 0; k < n; ++k) {
    X.push_back(MakePose(RotZ(yaw),
                         k * step_m * direction + Eigen::Vector3d(0, 0, 0.5 * kEdge + k * kEdge)));
  }
  return X;
}

const Eigen::Vector3d kDiagonal = Eigen::Vector3d(1, 1, 0).normalized();

TEST(StackMargin, MatchesTheStaticsOfStraightAndSteppedStacks) {
  EXPECT_EQ(StackMarginM({}), std::numeric_limits<double>::infinity());
  EXPECT_EQ(StackMarginM(Staircase(1, 0.004)), std::numeric_limits<double>::infinity());
  // Straight: the centre of mass over the middle of every face.
  EXPECT_NEAR(StackMarginM(Staircase(9, 0.0)), 0.5 * kEdge, 1e-15);
  // Two blocks, the top one s off along a face normal: 10 mm - s.
  EXPECT_NEAR(StackMarginM(Staircase(2, 0.003)), 0.5 * kEdge - 0.003, 1e-15);
  // Three, each s further: over the bottom block, the upper two's centre of
  // mass is 1.5 s off (the weakest interface): 10 mm - 1.5 s.
  EXPECT_NEAR(StackMarginM(Staircase(3, 0.004)), 0.5 * kEdge - 0.006, 1e-15);
  // n blocks: over the bottom one, (n / 2) s off.
  EXPECT_NEAR(StackMarginM(Staircase(5, 0.002)), 0.5 * kEdge - 2.5 * 0.002, 1e-15);
  // Along the diagonal, towards a corner, each edge's line is only
  // s / sqrt(2) nearer: 10 mm - 1.5 s / sqrt(2) for three.
  EXPECT_NEAR(StackMarginM(Staircase(3, 0.004, kDiagonal)),
              0.5 * kEdge - 1.5 * 0.004 / std::sqrt(2.0), 1e-15);
  // The same staircase with the blocks turned 45 degrees: along a face
  // normal again.
  EXPECT_NEAR(StackMarginM(Staircase(3, 0.004, kDiagonal, M_PI / 4)), 0.5 * kEdge - 0.006, 1e-15);
  // A top block over the edge of the one below: negative.
  EXPECT_LT(StackMarginM(Staircase(2, 0.012)), 0.0);
}

// Between the inscribed and (inside) the circumscribed discs' answers, and the same
// for the stack moved and turned as a whole or its blocks turned by
// quarter turns (a cube's footprint is the same square).
TEST(StackMargin, LiesBetweenTheDiscModelsAndIsInvariantUnderRigidMotions) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> step(-0.008, 0.008), angle(-M_PI, M_PI), shift(-0.5, 0.5);
  const auto disc_margin = [](const std::vector<Eigen::Isometry3d>& X, double radius) {
    double least = std::numeric_limits<double>::infinity();
    for (std::size_t k = 1; k < X.size(); ++k) {
      Eigen::Vector2d com = Eigen::Vector2d::Zero();
      for (std::size_t j = k; j < X.size(); ++j) com += X[j].translation().head<2>();
      com /= double(X.size() - k);
      least = std::min({least, radius - (com - X[k - 1].translation().head<2>()).norm(),
                        radius - (com - X[k].translation().head<2>()).norm()});
    }
    return least;
  };
  for (int trial = 0; trial < 2000; ++trial) {
    const int n = 2 + int(rng() % 8);
    std::vector<Eigen::Isometry3d> X;
    Eigen::Vector3d p(0, 0, 0.5 * kEdge);
    for (int k = 0; k < n; ++k) {
      X.push_back(MakePose(RotZ(angle(rng)), p));
      p += Eigen::Vector3d(step(rng), step(rng), kEdge);
    }
    const double m = StackMarginM(X);
    EXPECT_GE(m, disc_margin(X, 0.5 * kEdge) - 1e-12) << "trial " << trial;
    // (Inside, where the margin is the distance to the patch's boundary.)
    if (m > 0.0) {
      EXPECT_LE(m, disc_margin(X, std::sqrt(0.5) * kEdge) + 1e-12) << "trial " << trial;
    }
    const Eigen::Isometry3d motion =
        MakePose(RotZ(angle(rng)), Eigen::Vector3d(shift(rng), shift(rng), 0.0));
    std::vector<Eigen::Isometry3d> moved, turned;
    for (std::size_t k = 0; k < X.size(); ++k) {
      moved.push_back(motion * X[k]);
      // A quarter turn about one of the block's own axes.
      const int axis = int(rng() % 3);
      turned.push_back(X[k] *
                       Eigen::Isometry3d(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::Unit(axis))));
    }
    EXPECT_NEAR(StackMarginM(moved), m, 1e-12) << "trial " << trial;
    EXPECT_NEAR(StackMarginM(turned), m, 1e-12) << "trial " << trial;
  }
}

// Whether a staircase of three blocks on red's goal plate is still standing
// after two seconds in Bullet.
bool StaircaseStands(double step_m, const Eigen::Vector3d& direction) {
  const Eigen::Vector3d goal = FindPlatform(PlatformKind::kGoal, Team::kRed).top_center_W;
  sim::SimConfig config;
  config.sensing = sim::SensingConfig::Exact();
  const char* names[] = {"cube_dynamic1", "cube_dynamic2", "cube_dynamic3"};
  for (int k = 0; k < 3; ++k) {
    config.initial_blocks.push_back(
        {names[k],
         MakePose(Eigen::Matrix3d::Identity(),
                  goal + k * step_m * direction + Eigen::Vector3d(0, 0, 0.5 * kEdge + k * kEdge))});
  }
  sim::CourseSim world(config);
  for (int k = 0; k < 100; ++k) world.Step();
  const std::vector<BlockState> blocks = world.TrueBlockStates();
  const BlockState* top = test::FindBlock(blocks, "cube_dynamic3");
  return top != nullptr && top->X_WB.translation().z() > goal.z() + 2.4 * kEdge;
}

// The margin's sign is the physics': 1.75 mm inside stands, 2 mm outside
// falls, along a face normal and along the diagonal (towards a corner, where
// the inscribed disc would say 2.9 mm sooner). Bullet tips such staircases
// from about 0.8 mm inside (its contacts' rounding).
TEST(StackMargin, ItsSignSaysWhichStaircaseBulletKeepsStanding) {
  for (const Eigen::Vector3d& direction : {Eigen::Vector3d(Eigen::Vector3d::UnitX()), kDiagonal}) {
    const double per_step = direction.x() == 1.0 ? 1.5 : 1.5 / std::sqrt(2.0);
    const double stands = (0.5 * kEdge - 0.00175) / per_step,
                 falls = (0.5 * kEdge + 0.002) / per_step;
    ASSERT_NEAR(StackMarginM(Staircase(3, stands, direction)), 0.00175, 1e-12);
    ASSERT_NEAR(StackMarginM(Staircase(3, falls, direction)), -0.002, 1e-12);
    EXPECT_TRUE(StaircaseStands(stands, direction)) << direction.transpose();
    EXPECT_FALSE(StaircaseStands(falls, direction)) << direction.transpose();
  }
}

TEST(TowerSites, AreTheGoalsCentreThenTheCornerNearestTheBase) {
  for (const Team team : {Team::kRed, Team::kBlue}) {
    const std::vector<Eigen::Vector2d> sites = TowerSitesB(team);
    const Eigen::Vector2d c = GoalCenterB(team).head<2>();
    ASSERT_EQ(sites.size(), 2u);
    EXPECT_EQ(sites[0], c);
    const Eigen::Vector2d d = sites[1] - c;
    EXPECT_NEAR(std::abs(d.x()), std::abs(d.y()), 1e-15);
    // A block there at any yaw stays on the plate and in the scoring box.
    EXPECT_LT(d.cwiseAbs().maxCoeff() + std::sqrt(0.5) * kEdge, 0.5 * course::kPlatformSizeM);
    // Beyond the centre tower's bottom search.
    EXPECT_GT(d.norm(), TowerSiteRadiusM(0));
    // Nearer the base than the other three corners.
    for (const Eigen::Vector2d& other :
         {Eigen::Vector2d(c + Eigen::Vector2d(-d.x(), d.y())),
          Eigen::Vector2d(c + Eigen::Vector2d(d.x(), -d.y())), Eigen::Vector2d(c - d)}) {
      EXPECT_LT(sites[1].norm(), other.norm());
    }
  }
}

// With a three-block tower at the centre: the centre's view has it, the
// first corner's is empty (its next block goes on the plate there).
TEST(TowerSites, ACornersTowerIsNotTheCentresTower) {
  const Eigen::Vector3d goal = FindPlatform(PlatformKind::kGoal, Team::kRed).top_center_W;
  sim::SimConfig config;
  config.sensing = sim::SensingConfig::Exact();
  const char* names[] = {"cube_dynamic1", "cube_dynamic2", "cube_dynamic3"};
  for (int k = 0; k < 3; ++k) {
    config.initial_blocks.push_back(
        {names[k], MakePose(Eigen::Matrix3d::Identity(),
                            goal + Eigen::Vector3d(0, 0, 0.5 * kEdge + k * kEdge))});
  }
  sim::CourseSim world(config);
  BlockMemory memory(Team::kRed);
  ArmHistory history;
  for (int k = 0; k < 30; ++k) {
    const Observation o = world.Observe(Team::kRed);
    history.Add(o.t_s, o.own.q);
    memory.Update(o, LynxModel::Al5d(), history, false);
    world.Step();
  }
  const std::vector<Eigen::Vector2d> sites = TowerSitesB(Team::kRed);
  const TowerView centre = ViewTower(memory, sites[0], 0.5, 0.003, TowerSiteRadiusM(0));
  EXPECT_EQ(centre.blocks.size(), 3u);
  const TowerView corner = ViewTower(memory, sites[1], 0.5, 0.003, TowerSiteRadiusM(1));
  EXPECT_TRUE(corner.blocks.empty());
  EXPECT_EQ(corner.next_layer, 1);
  EXPECT_NEAR((corner.next_B.head<2>() - sites[1]).norm(), 0.0, 1e-12);
  EXPECT_NEAR(corner.next_B.z(), GoalCenterB(Team::kRed).z() + 0.5 * kEdge, 1e-12);
}

// A placement at the nearest corner beside an eight-block centre tower: the
// gripper, open, and the held block stay out of the tower's column all the
// way down; a column over the corner itself leaves no placement.
TEST(ChoosePlacement, KeepsTheDescentClearOfAnotherTower) {
  const LynxModel model = LynxModel::Al5d();
  const Eigen::Vector3d goal = GoalCenterB(Team::kRed);
  const Eigen::Vector2d corner = TowerSitesB(Team::kRed)[1];
  const Column tower = BlockColumn(goal + Eigen::Vector3d(0, 0, 0.5 * kEdge + 7 * kEdge), 0.01);
  const Eigen::Isometry3d X_EC = Eigen::Isometry3d::Identity();
  const double gap = 0.001, approach = 0.03;
  for (int layer = 1; layer <= 3; ++layer) {
    const Eigen::Vector3d target(corner.x(), corner.y(),
                                 goal.z() + 0.5 * kEdge + (layer - 1) * kEdge);
    const std::optional<PlacementChoice> c =
        ChoosePlacement(model, X_EC, target, gap, approach, JointVector::Zero(), goal, {tower});
    ASSERT_TRUE(c.has_value()) << "layer " << layer;
    for (int k = 0; k <= 30; ++k) {
      Eigen::Isometry3d X =
          GripperPoseForBlock(X_EC, target + Eigen::Vector3d(0, 0, gap), c->R_BE, c->stacking_grip);
      X.translation().z() += approach * k / 30.0;
      IkOptions ik;
      ik.q_reference = c->q;
      const IkResult r = SolveIk(model, X, ik);
      ASSERT_TRUE(r.exact());
      for (const Eigen::Vector3d& p : GripperPoints(model, r.solutions.front(), &X_EC)) {
        if (p.z() < tower.top_z_m) {
          EXPECT_GT((p.head<2>() - tower.center_B).norm(), tower.radius_m) << "layer " << layer;
        }
      }
    }
    const Column over(Column{corner, 0.02, target.z() + kEdge});
    EXPECT_FALSE(
        ChoosePlacement(model, X_EC, target, gap, approach, JointVector::Zero(), goal, {over}))
        << "layer " << layer;
  }
}

// A cube turned theta about the vertical, with any of its 24 quarter-turn
// orientations before that, has its square at theta modulo a quarter turn
// (2000 seeded cases); the difference of two yaws is the least turn between
// the squares.
TEST(SquareYaw, IsTheFootprintsYawModuloAQuarterTurn) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> angle(-4.0 * M_PI, 4.0 * M_PI);
  std::uniform_int_distribution<int> quarter(0, 3);
  for (int i = 0; i < 2000; ++i) {
    const double theta = angle(rng);
    const Eigen::Matrix3d R_face = RotX(quarter(rng) * 0.5 * M_PI) *
                                   RotY(quarter(rng) * 0.5 * M_PI) *
                                   RotZ(quarter(rng) * 0.5 * M_PI);
    const double yaw = SquareYawRad(RotZ(theta) * R_face);
    ASSERT_GE(yaw, 0.0);
    ASSERT_LT(yaw, 0.5 * M_PI);
    ASSERT_LT(SquareYawDifferenceRad(yaw, theta), 1e-9) << "case " << i;
  }
  EXPECT_NEAR(SquareYawDifferenceRad(0.1, 0.1 + 3 * 0.5 * M_PI + 0.3), 0.3, 1e-12);
  EXPECT_NEAR(SquareYawDifferenceRad(0.1, 0.1 - 0.5 * M_PI - 0.3), 0.3, 1e-12);
  EXPECT_NEAR(SquareYawDifferenceRad(0.0, 0.25 * M_PI), 0.25 * M_PI, 1e-12);
}

// The first block on the goal, held turned by a seeded yaw in the gripper
// (and face over face), asked to go down square to a seeded yaw: it does,
// within kAlignedSquareYawRad (the gripper-down yaws that give it exactly
// are tried; within the bound the nearest configuration wins), where the eight usual
// gripper yaws alone leave it up to 22.5 degrees off; the error the choice
// reports is the one its rotation gives.
TEST(ChoosePlacement, PutsTheBlockSquareToTheYawAskedFor) {
  const LynxModel model = LynxModel::Al5d();
  const Eigen::Vector3d goal = GoalCenterB(Team::kRed);
  const Eigen::Vector3d target = goal + Eigen::Vector3d(0, 0, 0.5 * kEdge);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  std::uniform_int_distribution<int> quarter(0, 3);
  int off_without = 0;
  const int n = 100;
  for (int i = 0; i < n; ++i) {
    const Eigen::Isometry3d X_EC =
        MakePose(RotZ(angle(rng)) * RotX(quarter(rng) * 0.5 * M_PI), Eigen::Vector3d::Zero());
    const double wanted = angle(rng);
    const std::optional<PlacementChoice> c =
        ChoosePlacement(model, X_EC, target, 0.001, 0.03, JointVector::Zero(), goal, {}, wanted);
    ASSERT_TRUE(c.has_value()) << "case " << i;
    EXPECT_LE(c->square_yaw_error_rad, kAlignedSquareYawRad) << "case " << i;
    EXPECT_NEAR(SquareYawDifferenceRad(SquareYawRad(c->R_BE * X_EC.linear()), wanted),
                c->square_yaw_error_rad, 1e-9);
    const std::optional<PlacementChoice> plain =
        ChoosePlacement(model, X_EC, target, 0.001, 0.03, JointVector::Zero(), goal);
    ASSERT_TRUE(plain.has_value());
    EXPECT_EQ(plain->white_up, c->white_up) << "case " << i;
    off_without += SquareYawDifferenceRad(SquareYawRad(plain->R_BE * X_EC.linear()), wanted) >
                   kAlignedSquareYawRad;
  }
  // Uniform yaws: the nearest of the eight is more than 10 degrees off in
  // about (22.5 - 10) / 22.5 of the cases.
  EXPECT_GT(off_without, n / 3);
}

// The optimal policy's decision: a tower with a staircase of three blocks
// 5.5 mm apart on top (margin 1.75 mm; with the next block on it, pulled
// 3 mm back towards the axis, 1.83 mm: under the policy's 2 mm) gets no
// more blocks; the static goes to the plate's corner, and the tower stands
// untouched. With the decision turned off, the static goes on the
// staircase (where it toppled the one on four straight blocks in 8 of 8
// trials with other grasps, the three-block one in 1 of 8).
struct SecondTowerRun {
  int towers_started = 0;
  Eigen::Vector3d first_static_W = Eigen::Vector3d::Zero();
  double tower_moved_m = 0.0;
};

SecondTowerRun PlaceOneStatic(sim::SimConfig config, OptimalPolicyOptions options,
                              const std::vector<std::string>& goal_blocks);

// `straight` blocks on the goal's centre, then the staircase.
SecondTowerRun RunBesideAStaircase(int straight, bool new_tower_when_unstable) {
  const Eigen::Vector3d goal = FindPlatform(PlatformKind::kGoal, Team::kRed).top_center_W;
  sim::SimConfig config;
  const std::vector<std::string> names = {"cube_dynamic1", "cube_dynamic2", "cube_dynamic3",
                                          "cube_dynamic4", "cube_dynamic5", "cube_static1",
                                          "cube_static3"};
  const int n = straight + 3;
  for (int k = 0; k < n; ++k) {
    const double x = 0.0055 * std::max(0, k - straight);
    config.initial_blocks.push_back(
        {names[k], MakePose(Eigen::Matrix3d::Identity(),
                            goal + Eigen::Vector3d(x, 0.0, 0.5 * kEdge + k * kEdge))});
  }
  OptimalPolicyOptions options;
  options.tower.new_tower_when_unstable = new_tower_when_unstable;
  return PlaceOneStatic(config, options,
                        std::vector<std::string>(names.begin(), names.begin() + n));
}

// Red's optimal policy, static blocks only, with the world's blocks and one
// static on red's platform A (only the listed blocks are in the world),
// until it has placed that static (and a little after); `goal_blocks` are
// the blocks already on the goal, watched for moving.
SecondTowerRun PlaceOneStatic(sim::SimConfig config, OptimalPolicyOptions options,
                              const std::vector<std::string>& goal_blocks) {
  config.sensing = sim::SensingConfig::Exact();
  config.initial_blocks.push_back(
      {"cube_static2", MakePose(RotZ(0.3), Eigen::Vector3d(0.075, -0.225, 0.5 * kEdge))});
  sim::CourseSim world(config);
  options.blocks = BlockSet::kStaticOnly;
  OptimalPolicy policy(Team::kRed, options);
  for (int k = 0; k < 25; ++k) world.Step();  // settled
  const std::vector<BlockState> before = world.TrueBlockStates();
  // Until the first static is placed (and a little after).
  double placed_at_s = -1.0;
  while (world.time_s() < 15.0 && (placed_at_s < 0.0 || world.time_s() < placed_at_s + 0.5)) {
    const Observation o = world.Observe(Team::kRed);
    world.Observe(Team::kBlue);
    world.SetCommand(Team::kRed, policy.Step(o));
    world.Step();
    if (placed_at_s < 0.0 && policy.statistics().places_succeeded > 0) placed_at_s = world.time_s();
  }
  SecondTowerRun run;
  run.towers_started = policy.statistics().towers_started;
  const std::vector<BlockState> after = world.TrueBlockStates();
  for (const std::string& name : goal_blocks) {
    run.tower_moved_m =
        std::max(run.tower_moved_m, (test::FindBlock(after, name)->X_WB.translation() -
                                     test::FindBlock(before, name)->X_WB.translation())
                                        .norm());
  }
  for (const SkillRecord& r : policy.statistics().skills) {
    if (r.skill == "place" && r.succeeded) {
      run.first_static_W = test::FindBlock(after, r.target)->X_WB.translation();
      break;
    }
  }
  return run;
}

// Beside a low tower (three blocks) and a tall one (seven: the placement
// comes down from above it).
TEST(OptimalPolicy, BeginsASecondTowerBesideOneThatWouldNotCarryTheNextBlock) {
  const Eigen::Vector3d goal = FindPlatform(PlatformKind::kGoal, Team::kRed).top_center_W;
  const Eigen::Vector2d corner_B = TowerSitesB(Team::kRed)[1];
  const Eigen::Vector3d corner_W =
      X_WBase(Team::kRed) * Eigen::Vector3d(corner_B.x(), corner_B.y(), 0.0);
  for (const int straight : {0, 4}) {
    const SecondTowerRun on = RunBesideAStaircase(straight, true);
    EXPECT_EQ(on.towers_started, 1) << straight;
    // On the plate at the corner: 4 mm is a place's error.
    EXPECT_NEAR(on.first_static_W.z(), goal.z() + 0.5 * kEdge, 0.002) << straight;
    EXPECT_LT((on.first_static_W - corner_W).head<2>().norm(), 0.004) << straight;
    EXPECT_LT(on.tower_moved_m, 0.001) << straight;
    const SecondTowerRun off = RunBesideAStaircase(straight, false);
    EXPECT_EQ(off.towers_started, 0) << straight;
    EXPECT_GT((off.first_static_W - corner_W).head<2>().norm(), 0.02) << straight;
  }
}

// A tower that fell: one block left on the centre, two lying beside it on
// the plate, 26 and 27 mm off (as in seed 18 of the tuning matches, where
// blue then idled for 35 s). No descent onto the centre clears them; the
// next block goes to the corner instead, and nothing on the goal is
// touched.
TEST(OptimalPolicy, BeginsANewTowerWhenFallenBlocksBlockThePresentOne) {
  const Eigen::Vector3d goal = FindPlatform(PlatformKind::kGoal, Team::kRed).top_center_W;
  const Eigen::Vector2d corner_B = TowerSitesB(Team::kRed)[1];
  const Eigen::Vector3d corner_W =
      X_WBase(Team::kRed) * Eigen::Vector3d(corner_B.x(), corner_B.y(), 0.0);
  // Away from the corner: the corner's offset from the centre, turned.
  const Eigen::Vector3d to_corner = (corner_W - goal).normalized();
  const Eigen::Vector3d away = -to_corner, side(-to_corner.y(), to_corner.x(), 0.0);
  sim::SimConfig config;
  const Eigen::Vector3d up(0, 0, 0.5 * kEdge);
  config.initial_blocks = {
      {"cube_dynamic1", MakePose(Eigen::Matrix3d::Identity(), goal + up)},
      {"cube_dynamic2", MakePose(RotZ(0.4), goal + up + 0.026 * (0.6 * away + 0.8 * side))},
      {"cube_dynamic3", MakePose(RotZ(1.1), goal + up + 0.027 * (0.6 * away - 0.8 * side))}};
  const SecondTowerRun run = PlaceOneStatic(config, OptimalPolicyOptions{},
                                            {"cube_dynamic1", "cube_dynamic2", "cube_dynamic3"});
  EXPECT_EQ(run.towers_started, 1);
  EXPECT_NEAR(run.first_static_W.z(), goal.z() + 0.5 * kEdge, 0.002);
  EXPECT_LT((run.first_static_W - corner_W).head<2>().norm(), 0.004);
  EXPECT_LT(run.tower_moved_m, 0.001);
}

}  // namespace
}  // namespace lynxstack::control
