// Where a turntable block is set down to be taken again (parking.h), and
// the side pick's sweep it must keep out of (pick_skill.h).

#include "lynxstack/control/policies/parking.h"

#include <gtest/gtest.h>

#include <cmath>

#include "lynxstack/control/belief/arm_history.h"
#include "lynxstack/control/belief/block_memory.h"
#include "lynxstack/control/skills/pick_skill.h"
#include "lynxstack/core/block_randomizer.h"
#include "lynxstack/core/cube_grasps.h"

namespace lynxstack::control {
namespace {

// Along u (the base axis to the target) and across it, base frame.
Eigen::Vector3d Offset(const Eigen::Vector3d& target, double along_m, double across_m) {
  const Eigen::Vector3d u = Eigen::Vector3d(target.x(), target.y(), 0).normalized();
  const Eigen::Vector3d v(-u.y(), u.x(), 0);
  return target + along_m * u + across_m * v;
}

// Reference cases: the bounds are the stand-off (50 mm) plus half a finger
// (20 mm) plus a block's half-diagonal (14.1 mm) short of the target, and
// the open fingers' outer faces (28 mm) plus 14.1 mm across.
TEST(InSidePickSweep, ReferenceCases) {
  const LynxModel model = LynxModel::Al5d();
  const Eigen::Vector3d target(0.32, 0.07, 0.04);
  // Blue's seed-2 parking before the rule: 41 mm short, 15.5 mm across.
  EXPECT_TRUE(InSidePickSweep(model, target, Offset(target, -0.041, 0.0155)));
  EXPECT_TRUE(InSidePickSweep(model, target, Offset(target, -0.083, -0.041)));
  EXPECT_FALSE(InSidePickSweep(model, target, Offset(target, -0.086, 0.0)));
  EXPECT_FALSE(InSidePickSweep(model, target, Offset(target, -0.04, 0.043)));
  EXPECT_FALSE(InSidePickSweep(model, target, Offset(target, -0.04, -0.043)));
  // Beyond the target: the side pick never goes there.
  EXPECT_FALSE(InSidePickSweep(model, target, Offset(target, 0.02, 0.0)));
  // Heights do not matter: judged horizontally.
  EXPECT_TRUE(
      InSidePickSweep(model, target, Offset(target, -0.03, 0.0) + Eigen::Vector3d(0, 0, 0.1)));
}

// Over 300 of the course's layouts, both teams: the spot chosen for a held
// turntable block is 35 mm from every block seen on the platforms and out
// of the side-pick sweep of every own static no top grasp reaches (the far
// slots of platform A: 156 statics in the 300 cases), and a spot is
// found in nearly every layout (the platforms hold two statics each, with
// room to spare).
TEST(ChooseParking, KeepsOutOfTheStaticsSidePickSweepsOver300Layouts) {
  const LynxModel model = LynxModel::Al5d();
  int chosen = 0, cases = 0, side_picks = 0;
  CubeGraspOptions top_only;
  top_only.include_side_grasps = false;
  for (std::uint64_t seed = 1; seed <= 150; ++seed) {
    const std::vector<BlockState> spawn = RandomizeBlocks(seed);
    for (const Team team : {Team::kRed, Team::kBlue}) {
      ++cases;
      BlockMemory memory(team);
      ArmHistory history;
      for (int k = 0; k < 5; ++k) {
        Observation o;
        o.t_s = 0.02 * k;
        o.team = team;
        for (const BlockState& b : spawn) {
          if (b.name.find("dynamic") != std::string::npos) continue;  // on the table
          const std::optional<Eigen::Isometry3d> rest = IdealRestingPose(b.X_WB);
          ASSERT_TRUE(rest.has_value()) << b.name;
          o.blocks.push_back({b.name, o.t_s, *rest});
        }
        history.Add(o.t_s, o.own.q);
        memory.Update(o, model, history, false);
      }
      const std::optional<ParkingChoice> spot =
          ChooseParking(model, Eigen::Isometry3d::Identity(), memory, "cube_dynamic1",
                        JointVector::Zero(), PlaceOptions{});
      if (!spot) continue;
      ++chosen;
      for (const RememberedBlock& b : memory.blocks()) {
        if (b.place != BlockPlace::kOwnStaticA && b.place != BlockPlace::kOwnStaticB) continue;
        EXPECT_GE((b.p_B_mean - spot->p_B).head<2>().norm(), 0.035) << seed << " " << b.name;
        Eigen::Isometry3d X_BC = b.X_BC;
        X_BC.translation() = b.p_B_mean;
        if (b.kind != BlockKind::kStatic || !FeasibleCubeGrasps(model, X_BC, top_only).empty())
          continue;
        ++side_picks;
        EXPECT_FALSE(InSidePickSweep(model, b.p_B_mean, spot->p_B)) << seed << " " << b.name;
      }
    }
  }
  EXPECT_GE(chosen, cases * 95 / 100);
  EXPECT_GE(side_picks, cases / 5);
}

// A spot where a set-down failed is not chosen again: the next choice is
// 20 mm or more from it, and from a second one after that.
TEST(ChooseParking, AvoidsSpotsWhereASetDownFailed) {
  const LynxModel model = LynxModel::Al5d();
  BlockMemory memory(Team::kRed);
  ArmHistory history;
  history.Add(0.0, JointVector::Zero());
  const Eigen::Isometry3d X_EC = Eigen::Isometry3d::Identity();
  std::vector<Eigen::Vector3d> failed;
  for (int k = 0; k < 3; ++k) {
    const std::optional<ParkingChoice> spot = ChooseParking(
        model, X_EC, memory, "cube_dynamic1", JointVector::Zero(), PlaceOptions{}, failed);
    ASSERT_TRUE(spot.has_value()) << k;
    for (const Eigen::Vector3d& f : failed) EXPECT_GE((spot->p_B - f).head<2>().norm(), 0.02) << k;
    failed.push_back(spot->p_B);
  }
}

}  // namespace
}  // namespace lynxstack::control
