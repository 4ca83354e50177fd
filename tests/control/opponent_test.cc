// What the optimal policy reads off the opponent's observed joints: which
// blocks are at its fingers, in the policy's own base frame (a frame
// mistake puts the opponent's gripper half a metre off).

#include "lynxstack/control/belief/opponent.h"

#include <gtest/gtest.h>

#include <random>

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

}  // namespace
}  // namespace lynxstack::control
