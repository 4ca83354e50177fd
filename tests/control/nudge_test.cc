// Pushing turntable blocks apart (nudge.h, nudge_skill.h): the choice of a
// push on clusters no face of which can be grasped, the skill alone in the
// simulator, and the optimal policy on a cluster.

#include "lynxstack/control/skills/nudge.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "control/skill_harness.h"
#include "lynxstack/control/policies/optimal_policy.h"
#include "lynxstack/control/skills/nudge_skill.h"
#include "lynxstack/core/course_world.h"
#include "lynxstack/core/geometry.h"
#include "lynxstack/ocp/finger_clearance.h"
#include "lynxstack/sim/course_sim.h"

namespace lynxstack::control {
namespace {

constexpr double kDeg = M_PI / 180.0;

// Blocks on the table (world frame, mm and degrees), its axis at the origin.
struct Placed {
  double x_mm, y_mm, yaw_deg;
};

estimators::TurntableEstimate EstimateOf(const std::vector<Placed>& blocks) {
  estimators::TurntableEstimate e;
  e.omega_rad_per_s = 0.5;
  e.height_m = course::kTurntableTopZM + 0.5 * course::kBlockEdgeM;
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    const Eigen::Vector2d p(1e-3 * blocks[k].x_mm, 1e-3 * blocks[k].y_mm);
    e.tracks.push_back({BlockName(BlockKind::kDynamic, int(k) + 1), p.norm(),
                        std::atan2(p.y(), p.x()), blocks[k].yaw_deg * kDeg});
  }
  return e;
}

std::vector<std::string> Names(const estimators::TurntableEstimate& e) {
  std::vector<std::string> names;
  for (const auto& t : e.tracks) names.push_back(t.name);
  return names;
}

const GripperModel kGripper;
const double kGraspHalfOpening = kGripper.HalfOpeningM(18.0);  // the policy's approach

// Three blocks 0.5 to 2 mm apart at their nearest, no face of any clear of
// the others (found by sampling tight triples: 5 % of them are so), around
// (40, 10) mm on the table.
const std::vector<Placed> kCluster = {{40.0, 10.0, 79.7}, {59.5, -10.1, 33.8}, {33.8, -19.7, 23.6}};

TEST(Nudge, NoFaceOfAClusterIsClearAndAPushFreesOne) {
  const estimators::TurntableEstimate e = EstimateOf(kCluster);
  EXPECT_TRUE(GraspableBlocks(kGripper, kGraspHalfOpening, e, 0.0).empty());
  const std::optional<Nudge> nudge = ChooseNudge(kGripper, kGraspHalfOpening, e, 0.0, Names(e));
  ASSERT_TRUE(nudge.has_value());
  EXPECT_EQ(nudge->graspable_before, 0);
  EXPECT_GE(nudge->graspable_after, 1);
  // Moved as chosen (the blocks it meets carried along), that many blocks
  // have a clear face with the push's margin.
  std::vector<TableBlock> before;
  std::size_t pushed_index = 0;
  for (const auto& t : e.tracks) {
    if (t.name == nudge->block) pushed_index = before.size();
    before.push_back({t.name, e.Position(t, 0.0).head<2>(), e.Motion(t).Yaw(0.0)});
  }
  const std::vector<TableBlock> after =
      AfterPush(before, pushed_index,
                Eigen::Vector2d(std::cos(nudge->heading_W_rad), std::sin(nudge->heading_W_rad)),
                nudge->distance_m);
  int clear = 0;
  for (std::size_t i = 0; i < after.size(); ++i) {
    clear += HasClearFace(kGripper, kGraspHalfOpening, after, i, NudgeOptions{}.grasp_margin_m);
  }
  EXPECT_EQ(clear, nudge->graspable_after);
}

// The chain model at hand-computed cases (mm; all blocks turned alike).
TEST(Nudge, APushCarriesTheBlocksItMeetsByWhatIsLeft) {
  const auto at = [](double x_mm, double y_mm) {
    return TableBlock{"b", Eigen::Vector2d(1e-3 * x_mm, 1e-3 * y_mm), 0.0};
  };
  const Eigen::Vector2d ex(1.0, 0.0), ey(0.0, 1.0);
  int carried = -1;
  // Touching face to face, pushed along the face they share: it slides
  // along the other, which stays.
  std::vector<TableBlock> after = AfterPush({at(0, 40), at(20, 40)}, 0, ey, 0.025, &carried);
  EXPECT_EQ(carried, 0);
  EXPECT_NEAR((after[1].p_W - Eigen::Vector2d(0.020, 0.040)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(after[0].p_W.y(), 0.065, 1e-12);
  // In a row, 2 and 3 mm apart, pushed 15 mm along it: the second moves 13
  // mm, the third 10 (to the half-millimetre steps of the model).
  after = AfterPush({at(0, 0), at(22, 0), at(45, 0)}, 0, ex, 0.015, &carried);
  EXPECT_EQ(carried, 2);
  EXPECT_NEAR(after[1].p_W.x() - 0.022, 0.013, 0.0005);
  EXPECT_NEAR(after[2].p_W.x() - 0.045, 0.010, 0.0005);
  // Gaps of 0.5 and 2 mm: the third moves 15 - 2.5 mm; a block beside the
  // path (its square clear of the row's) stays.
  after = AfterPush({at(0, 0), at(20.5, 0), at(42.5, 0), at(27, 25)}, 0, ex, 0.015, &carried);
  EXPECT_NEAR(after[2].p_W.x() - 0.0425, 0.0125, 0.0005);
  EXPECT_NEAR((after[3].p_W - Eigen::Vector2d(0.027, 0.025)).norm(), 0.0, 1e-12);
}

// Four blocks in a 2 x 2 square, 2 mm apart: every face is blocked; the
// closed fingers have no room between the blocks, and no push from
// outside (a row of two carried along) leaves a face clear by the push's
// 5 mm margin with every block within 75 mm of the axis. No push is chosen.
TEST(Nudge, NoPushWhereTheFingersCannotGo) {
  const estimators::TurntableEstimate e =
      EstimateOf({{30, 0, 0}, {52, 0, 0}, {30, 22, 0}, {52, 22, 0}});
  EXPECT_TRUE(GraspableBlocks(kGripper, kGraspHalfOpening, e, 0.0).empty());
  EXPECT_FALSE(ChooseNudge(kGripper, kGraspHalfOpening, e, 0.0, Names(e)));
}

// Tight clusters sampled at random (seeded): three or four blocks within 30
// mm of the first, their squares 0.5 mm apart at least. Of those no face of
// which is clear, a push is found for most (24 of 25 in the sample the
// header quotes: that one, here); and the chain model of the push moves
// blocks without driving one into another: after it no two squares
// overlap by more than the model's half-millimetre step.
TEST(Nudge, PushesAreFoundForMostClustersAndMoveNoBlockIntoAnother) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  int clusters = 0, ungraspable = 0, found = 0;
  for (const int n : {3, 4}) {
    for (int trial = 0; trial < 300;) {
      std::vector<TableBlock> blocks = {{"cube_dynamic1", {0.04, 0.0}, 0.8 * U(rng)}};
      for (int attempt = 0; attempt < 1000 && int(blocks.size()) < n; ++attempt) {
        const Eigen::Vector2d p = blocks[0].p_W + 0.03 * Eigen::Vector2d(U(rng), U(rng));
        const double yaw = 0.8 * U(rng);
        bool apart = true;
        for (const TableBlock& o : blocks) {
          apart = apart && ocp::CubeToCubeClearance(p, yaw, o.p_W, o.yaw_rad) > 0.0005;
        }
        if (apart)
          blocks.push_back({BlockName(BlockKind::kDynamic, int(blocks.size()) + 1), p, yaw});
      }
      if (int(blocks.size()) < n) continue;
      ++trial;
      ++clusters;
      estimators::TurntableEstimate e;
      e.omega_rad_per_s = 0.5;
      for (const TableBlock& b : blocks) {
        e.tracks.push_back({b.name, b.p_W.norm(), std::atan2(b.p_W.y(), b.p_W.x()), b.yaw_rad});
      }
      if (!GraspableBlocks(kGripper, kGraspHalfOpening, e, 0.0).empty()) continue;
      ++ungraspable;
      const std::optional<Nudge> nudge = ChooseNudge(kGripper, kGraspHalfOpening, e, 0.0, Names(e));
      if (!nudge) continue;
      ++found;
      std::size_t i = 0;
      while (blocks[i].name != nudge->block) ++i;
      const Eigen::Vector2d u(std::cos(nudge->heading_W_rad), std::sin(nudge->heading_W_rad));
      const std::vector<TableBlock> after = AfterPush(blocks, i, u, nudge->distance_m);
      for (std::size_t a = 0; a < after.size(); ++a) {
        for (std::size_t b = a + 1; b < after.size(); ++b) {
          EXPECT_GT(ocp::CubeToCubeClearance(after[a].p_W, after[a].yaw_rad, after[b].p_W,
                                             after[b].yaw_rad),
                    -0.0006)
              << "cluster " << clusters << ": " << after[a].name << " and " << after[b].name;
        }
      }
    }
  }
  EXPECT_EQ(clusters, 600);
  EXPECT_GE(ungraspable, 20);
  EXPECT_GE(found, 0.8 * ungraspable) << found << " of " << ungraspable;
  std::printf("clusters %d, no face clear %d, a push found %d\n", clusters, ungraspable, found);
}

// Only the given blocks, on the table as placed; the table turns at 0.5
// rad/s from t = 0.
sim::SimConfig TableWith(const std::vector<Placed>& blocks) {
  sim::SimConfig config;
  config.sensing = sim::SensingConfig::Camera();
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    config.initial_blocks.push_back(
        {BlockName(BlockKind::kDynamic, int(k) + 1),
         MakePose(RotZ(blocks[k].yaw_deg * kDeg),
                  Eigen::Vector3d(1e-3 * blocks[k].x_mm, 1e-3 * blocks[k].y_mm,
                                  course::kTurntableTopZM + 0.5 * course::kBlockEdgeM))});
  }
  return config;
}

// A block's centre in the table's turning frame (where it was placed at
// t = 0 had the table not moved it).
Eigen::Vector2d InTableFrame(const sim::CourseSim& world, const BlockState& b) {
  return Eigen::Rotation2Dd(-world.TurntableAngle()) * b.X_WB.translation().head<2>();
}

// Two blocks touching face to face: the first is pushed 25 mm along the
// face they share (a shear: the fingers come down beside it, not between
// them). In the table's frame it moves at least 20 mm that way and the
// other less than 3 mm; both stay upright on the table.
TEST(NudgeSkill, PushesATouchingBlockAlongTheTable) {
  const std::vector<Placed> pair = {{0.0, 40.0, 0.0}, {20.0, 40.0, 0.0}};
  sim::CourseSim world(TableWith(pair));
  const Eigen::Vector2d u(0.0, 1.0);  // in the table's frame at t = 0: outwards
  const LynxModel model = LynxModel::Al5d();
  ocp::InterceptionPlanner planner(model);
  test::HarnessPolicy policy(
      [&](SkillContext& ctx, int, const std::optional<HeldBlock>&) -> std::unique_ptr<Skill> {
        // Wait for the tracker, then push along +y of the table's frame.
        if (!ctx.tracker.has_estimate() ||
            ctx.tracker.estimate().Find("cube_dynamic1") == nullptr ||
            ctx.tracker.estimate().Find("cube_dynamic2") == nullptr) {
          return nullptr;
        }
        Nudge n;
        n.block = "cube_dynamic1";
        n.t_s = ctx.obs.t_s;
        n.heading_W_rad = std::atan2(u.y(), u.x()) + world.TurntableAngle();
        n.distance_m = 0.025;
        return std::make_unique<NudgeSkill>(n, planner);
      },
      1, /*use_tracker=*/true);
  test::RunSkills(world, policy, 15.0);
  ASSERT_EQ(policy.statuses().size(), 1u);
  EXPECT_EQ(policy.statuses()[0], SkillStatus::kSucceeded) << policy.failures()[0];
  const std::vector<BlockState> blocks = world.TrueBlockStates();
  const BlockState* a = test::FindBlock(blocks, "cube_dynamic1");
  const BlockState* b = test::FindBlock(blocks, "cube_dynamic2");
  ASSERT_TRUE(a && b);
  const Eigen::Vector2d a0(0.0, 0.040), b0(0.020, 0.040);
  EXPECT_GE((InTableFrame(world, *a) - a0).dot(u), 0.020);
  EXPECT_LT((InTableFrame(world, *b) - b0).norm(), 0.003);
  for (const BlockState* s : {a, b}) {
    EXPECT_GT(s->X_WB.linear()(2, 2), std::cos(10 * kDeg)) << s->name;
    EXPECT_NEAR(s->X_WB.translation().z(), course::kTurntableTopZM + 0.5 * course::kBlockEdgeM,
                0.002)
        << s->name;
  }
}

struct ClusterRun {
  int lifted = 0;
  int nudges = 0;
  int score = 0;
};

ClusterRun PlayCluster(bool nudge) {
  sim::CourseSim world(TableWith(kCluster));
  OptimalPolicyOptions options;
  options.nudge_clusters = nudge;
  OptimalPolicy policy(Team::kRed, options);
  while (world.time_s() < 40.0) {
    const Observation o = world.Observe(Team::kRed);
    world.Observe(Team::kBlue);
    world.SetCommand(Team::kRed, policy.Step(o));
    world.Step();
  }
  return {policy.statistics().interceptions_succeeded, policy.statistics().nudges_succeeded,
          world.Score().red.score};
}

// The optimal policy alone with the three clustered blocks: without
// pushes none is a candidate (no face clear); with them the cluster is
// pushed apart and every block taken and stacked: three turntable blocks
// at altitudes 10, 30 and 50 mm are 3 (2 + 4 + 6) = 36 points, white faces
// aside.
TEST(OptimalPolicy, PushesApartAClusterNoFaceOfWhichCanBeGrasped) {
  const ClusterRun off = PlayCluster(false);
  EXPECT_EQ(off.lifted, 0);
  EXPECT_EQ(off.score, 0);
  const ClusterRun on = PlayCluster(true);
  EXPECT_GE(on.nudges, 1);
  EXPECT_EQ(on.lifted, 3);
  EXPECT_GE(on.score, 36);
}

}  // namespace
}  // namespace lynxstack::control
