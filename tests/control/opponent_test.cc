// What the optimal policy reads off the opponent's observed joints: which
// blocks are at its fingers, in the policy's own base frame (a frame
// mistake puts the opponent's gripper half a metre off).

#include "lynxstack/control/belief/opponent.h"

#include <gtest/gtest.h>

#include <random>

#include "lynxstack/control/belief/gripper_down.h"
#include "lynxstack/core/forward_kinematics.h"

namespace lynxstack::control {
namespace {

// 1000 seeded opponent configurations, a block at a seeded offset from its
// gripper's centre (in the world): held when within 40 mm, for either team
// looking at the other.
TEST(OpponentView, HoldsTheBlocksWithin40MmOfItsGripper) {
  const LynxModel model = LynxModel::Al5d();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int held = 0;
  for (int i = 0; i < 1000; ++i) {
    const Team own = i % 2 == 0 ? Team::kRed : Team::kBlue;
    const Team other = own == Team::kRed ? Team::kBlue : Team::kRed;
    OpponentView view(model, own);
    Observation o;
    o.team = own;
    for (int j = 0; j < kNumArmJoints; ++j) {
      const double lo = model.lower_limits()[j], hi = model.upper_limits()[j];
      o.opponent.q[j] = lo + (hi - lo) * unit(rng);
    }
    view.Update(o, BlockMemory(own));
    const Eigen::Vector3d gripper_W =
        X_WBase(other) * EndEffectorPose(model, o.opponent.q).translation();
    const Eigen::Vector3d direction =
        Eigen::Vector3d(unit(rng) - 0.5, unit(rng) - 0.5, unit(rng) - 0.5).normalized();
    const double r = 0.08 * unit(rng);
    RememberedBlock b;
    b.name = "cube_dynamic1";
    b.kind = BlockKind::kDynamic;
    b.latest.X_WB.translation() = gripper_W + r * direction;
    if (std::abs(r - 0.04) < 1e-9) continue;
    EXPECT_EQ(view.Holds(b), r < 0.04) << "case " << i << ", " << 1e3 * r << " mm";
    // Its gripper as the view has it, in the own base frame.
    EXPECT_LT((X_WBase(own) * view.gripper_B() - gripper_W).norm(), 1e-12);
    held += r < 0.04;
  }
  EXPECT_GT(held, 400);
  EXPECT_LT(held, 600);
}

// Where the other arm's gripper comes down: to its own statics (it plays
// the game, statics first) or to the table's blocks. Its gripper set down
// by inverse kinematics over each of its static plates and over the
// table's centre, at heights above a block's top on either side of the
// 12 mm threshold, for either team looking at the other.
TEST(OpponentView, SeesTheOtherArmComeDownToItsStaticsOrToTheTable) {
  const LynxModel model = LynxModel::Al5d();
  const double block_top_over_plate_m = course::kBlockEdgeM;
  for (const Team own : {Team::kRed, Team::kBlue}) {
    const Team other = own == Team::kRed ? Team::kBlue : Team::kRed;
    const Eigen::Isometry3d X_OW = X_WBase(other).inverse();  // the other arm's base frame
    struct Place {
      const char* what;
      Eigen::Vector3d top_W;  // a block's top there
      bool statics;
    };
    const std::vector<Place> places = {
        {"its static A",
         FindPlatform(PlatformKind::kStaticA, other).top_center_W +
             Eigen::Vector3d(0, 0, block_top_over_plate_m),
         true},
        {"its static B",
         FindPlatform(PlatformKind::kStaticB, other).top_center_W +
             Eigen::Vector3d(0, 0, block_top_over_plate_m),
         true},
        {"the table", Eigen::Vector3d(0.03, -0.02, course::kTurntableTopZM + course::kBlockEdgeM),
         false},
    };
    for (const Place& place : places) {
      for (const double above_m : {0.004, 0.020}) {
        JointVector q;
        ASSERT_TRUE(GripperDownOver(model, X_OW * (place.top_W + Eigen::Vector3d(0, 0, above_m)),
                                    JointVector::Zero(), &q))
            << place.what;
        OpponentView view(model, own);
        Observation o;
        o.team = own;
        o.t_s = 1.5;
        o.opponent.q = q;
        view.Update(o, BlockMemory(own));
        const bool down = above_m < 0.012;
        EXPECT_EQ(view.reached_own_statics(), down && place.statics)
            << ToString(own) << " watching, " << place.what << ", " << 1e3 * above_m << " mm";
        EXPECT_EQ(view.last_reached_down_s(),
                  down && !place.statics ? 1.5 : -std::numeric_limits<double>::infinity())
            << ToString(own) << " watching, " << place.what << ", " << 1e3 * above_m << " mm";
      }
    }
  }
}

}  // namespace
}  // namespace lynxstack::control
