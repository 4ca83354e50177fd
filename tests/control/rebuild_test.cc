// The optimal policy's rebuild: blocks lying loose on the own goal plate
// (a tower that fell) are taken off it and stacked again.

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "lynxstack/control/belief/tower.h"
#include "lynxstack/control/policies/optimal_policy.h"
#include "lynxstack/core/course_world.h"
#include "lynxstack/core/geometry.h"
#include "lynxstack/sim/course_sim.h"

namespace lynxstack::control {
namespace {

struct RebuildRun {
  int score = 0;
  int score_at_start = 0;
  int goal_picks = 0;
  int stack_height = 0;  // blocks in the tallest straight stack on the goal
};

// Only the given blocks, lying flat on red's goal plate at offsets from its
// centre (a knocked tower's blocks); red's optimal policy plays 30 s alone.
RebuildRun RebuildFrom(const std::vector<Eigen::Vector2d>& offsets, bool rebuild) {
  const Eigen::Vector3d goal = FindPlatform(PlatformKind::kGoal, Team::kRed).top_center_W;
  sim::SimConfig config;
  config.sensing = sim::SensingConfig::Camera();
  for (std::size_t k = 0; k < offsets.size(); ++k) {
    config.initial_blocks.push_back(
        {BlockName(BlockKind::kDynamic, int(k) + 1),
         MakePose(RotZ(0.4 * double(k)), goal + Eigen::Vector3d(offsets[k].x(), offsets[k].y(),
                                                                0.5 * course::kBlockEdgeM))});
  }
  sim::CourseSim world(config);
  OptimalPolicyOptions options;
  options.rebuild_from_goal = rebuild;
  OptimalPolicy policy(Team::kRed, options);
  RebuildRun run;
  run.score_at_start = world.Score().red.score;
  while (world.time_s() < 30.0) {
    const Observation o = world.Observe(Team::kRed);
    world.Observe(Team::kBlue);
    world.SetCommand(Team::kRed, policy.Step(o));
    world.Step();
  }
  run.score = world.Score().red.score;
  run.goal_picks = policy.statistics().goal_picks;
  // The tallest stack: blocks whose centres lie within 5 mm of one
  // another's vertical, one edge apart.
  const std::vector<BlockState> blocks = world.TrueBlockStates();
  for (const BlockState& bottom : blocks) {
    const Eigen::Vector3d p0 = bottom.X_WB.translation();
    if (std::abs(p0.z() - (goal.z() + 0.5 * course::kBlockEdgeM)) > 0.003) continue;
    int height = 1;
    for (const BlockState& b : blocks) {
      const Eigen::Vector3d p = b.X_WB.translation();
      if ((p - p0).head<2>().norm() < 0.005 && p.z() > p0.z() + 0.5 * course::kBlockEdgeM) ++height;
    }
    run.stack_height = std::max(run.stack_height, height);
  }
  return run;
}

// Four turntable blocks scattered over the plate, 35 to 40 mm apart (a
// tower knocked over): 24 points where they lie (2 V each, white faces
// aside). Without the rebuild nothing moves them. With it the policy stacks
// them again: the near ones from above, those beyond a top grasp's reach
// from the side. The one at -35 mm in y is not taken: no top grasp reaches
// it, and other blocks (the centre one, then the new stack) lie in a side
// grasp's sweep (InSidePickSweep). So three go on a stack, each lifted from layer 1 to 1, 2 and 3:
// at least 3 (0 + 2 + 4) = 18 points more.
TEST(OptimalPolicy, RebuildsAFallenTowerFromTheGoalPlate) {
  const std::vector<Eigen::Vector2d> scattered = {
      {0.0, 0.0}, {0.035, 0.0}, {-0.03, 0.025}, {0.0, -0.035}};
  const RebuildRun off = RebuildFrom(scattered, /*rebuild=*/false);
  EXPECT_EQ(off.goal_picks, 0);
  EXPECT_EQ(off.score, off.score_at_start);
  EXPECT_EQ(off.stack_height, 1);
  const RebuildRun on = RebuildFrom(scattered, /*rebuild=*/true);
  EXPECT_GE(on.goal_picks, 3);
  EXPECT_GE(on.stack_height, 3);
  EXPECT_GE(on.score, on.score_at_start + 18);
}

}  // namespace
}  // namespace lynxstack::control
