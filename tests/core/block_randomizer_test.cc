#include "lynxstack/core/block_randomizer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "lynxstack/core/geometry.h"
#include "test_utils/compare_matrices.h"

namespace lynxstack {
namespace {

using test::CompareMatrices;

TEST(BlockRandomizer, SameSeedSameLayoutBitForBit) {
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    const std::vector<BlockState> a = RandomizeBlocks(seed);
    const std::vector<BlockState> b = RandomizeBlocks(seed);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].name, b[i].name);
      EXPECT_TRUE(a[i].X_WB.matrix() == b[i].X_WB.matrix());  // exact equality
    }
  }
  EXPECT_FALSE(RandomizeBlocks(1)[0].X_WB.matrix() == RandomizeBlocks(2)[0].X_WB.matrix());
}

TEST(BlockRandomizer, LayoutFollowsTheCourseDistribution) {
  const std::array<Eigen::Vector2d, 5> turntable_nominal = {
      {{-0.06, 0.0}, {0.06, 0.0}, {0.0, 0.06}, {0.0, -0.06}, {0.0, 0.0}}};
  const std::set<std::pair<int, int>> slots_a = {{-125, 275}, {-75, 275}, {-125, 225}, {-75, 225}};
  const std::set<std::pair<int, int>> slots_b = {{-25, 400}, {-25, 350}, {25, 400}, {25, 350}};
  const int kSeeds = 3000;
  int white_up = 0, samples = 0;
  std::set<std::pair<int, int>> used_a, used_b;
  for (int seed = 0; seed < kSeeds; ++seed) {
    const std::vector<BlockState> blocks = RandomizeBlocks(std::uint64_t(seed));
    ASSERT_EQ(blocks.size(), 13u);
    EXPECT_EQ(blocks[0].name, "cube_dynamic1");
    for (int i = 0; i < 5; ++i) {
      const Eigen::Vector3d p = blocks[i].X_WB.translation();
      EXPECT_LE((p.head<2>() - turntable_nominal[i]).cwiseAbs().maxCoeff(), 0.018);
      EXPECT_EQ(p.z(), course::kDropHeightM);
    }
    std::set<std::pair<int, int>> seen_a, seen_b;
    for (int k = 0; k < 4; ++k) {
      const BlockState& blue = blocks[5 + 2 * k];
      const BlockState& red = blocks[6 + 2 * k];
      EXPECT_EQ(ParseBlockName(blue.name)->owner, Team::kBlue);
      EXPECT_EQ(ParseBlockName(red.name)->owner, Team::kRed);
      // Red's block is blue's turned by pi about world z.
      EXPECT_TRUE(CompareMatrices(
          red.X_WB.matrix(), (MakePose(RotZ(M_PI), Eigen::Vector3d::Zero()) * blue.X_WB).matrix(),
          1e-15));
      // Blue's block is within 13 mm of a slot of the right platform.
      const auto& slots = k < 2 ? slots_a : slots_b;
      auto& seen = k < 2 ? seen_a : seen_b;
      const Eigen::Vector2d p = blue.X_WB.translation().head<2>() * 1e3;
      bool near_slot = false;
      for (const auto& s : slots) {
        if (std::abs(p.x() - s.first) <= 13.0 && std::abs(p.y() - s.second) <= 13.0) {
          near_slot = true;
          seen.insert(s);
        }
      }
      EXPECT_TRUE(near_slot) << blue.name << " at " << p.transpose();
    }
    EXPECT_EQ(seen_a.size(), 2u);  // two different slots of each platform
    EXPECT_EQ(seen_b.size(), 2u);
    used_a.insert(seen_a.begin(), seen_a.end());
    used_b.insert(seen_b.begin(), seen_b.end());
    // Orientation: a face is exactly down (roll, pitch multiples of pi/2).
    for (int i = 0; i < 9; ++i) {  // dynamic and blue's (red's are copies)
      const Eigen::Matrix3d& R = blocks[i].X_WB.linear();
      EXPECT_NEAR(R.row(2).cwiseAbs().maxCoeff(), 1.0, 1e-12);
      white_up += R(2, 2) > 0.9 ? 1 : 0;
      ++samples;
    }
  }
  EXPECT_EQ(used_a.size(), 4u);
  EXPECT_EQ(used_b.size(), 4u);
  // White face up with probability 1/8 (2 of the 16 roll-pitch pairs);
  // 27,000 samples: standard error 0.002, tolerance 5 standard errors.
  EXPECT_NEAR(double(white_up) / samples, 0.125, 0.010);
}

TEST(BlockRandomizer, IdealRestingPosesAtSpecHeights) {
  for (std::uint64_t seed = 0; seed < 500; ++seed) {
    const std::vector<BlockState> spawned = RandomizeBlocks(seed);
    for (const BlockState& b : spawned) {
      const std::optional<Eigen::Isometry3d> X = IdealRestingPose(b.X_WB);
      ASSERT_TRUE(X.has_value()) << b.name << " has no support (seed " << seed << ")";
      const BlockIdentity id = *ParseBlockName(b.name);
      double expected_z = 0.06;  // turntable
      if (id.kind == BlockKind::kStatic) {
        const int k = (id.number - 1) / 2;  // 0, 1 on A; 2, 3 on B
        expected_z = k < 2 ? 0.010 : 0.030;
      }
      EXPECT_NEAR(X->translation().z(), expected_z, 1e-15) << b.name;
      EXPECT_TRUE(X->linear() == b.X_WB.linear());
    }
  }
  EXPECT_FALSE(SupportTopZ({0.3, 0.0}).has_value());  // over the floor
  EXPECT_EQ(*SupportTopZ({0.1, 0.5}), 0.04);          // blue goal
}

}  // namespace
}  // namespace lynxstack
