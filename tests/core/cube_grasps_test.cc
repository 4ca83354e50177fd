#include "lynxstack/core/cube_grasps.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "lynxstack/core/course_world.h"
#include "lynxstack/core/forward_kinematics.h"
#include "lynxstack/core/geometry.h"
#include "lynxstack/core/random_stream.h"
#include "test_utils/compare_matrices.h"

namespace lynxstack {
namespace {

using test::CompareMatrices;

// A block on the turntable, 60 mm from its centre, in blue's base frame.
Eigen::Isometry3d BlockOnTurntable(double phase_rad, double yaw_rad, double radius_m = 0.06) {
  const Eigen::Isometry3d X_BaseW = X_WBase(Team::kBlue).inverse();
  const Eigen::Vector3d p_W(radius_m * std::cos(phase_rad), radius_m * std::sin(phase_rad),
                            course::kTurntableTopZM + 0.01);
  return X_BaseW * MakePose(RotZ(yaw_rad), p_W);
}

TEST(CubeGrasps, EveryGraspReachesItsPoseWithFingersAcrossFaces) {
  const LynxModel model = LynxModel::Al5d();
  RandomStream rng(5);
  int with_top = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Eigen::Isometry3d X_BC =
        BlockOnTurntable(rng.Uniform(-M_PI, M_PI), rng.Uniform(0, M_PI), rng.Uniform(0.0, 0.09));
    const std::vector<CubeGrasp> grasps = FeasibleCubeGrasps(model, X_BC);
    bool top = false;
    for (const CubeGrasp& g : grasps) {
      const Eigen::Isometry3d X = EndEffectorPose(model, g.q);
      ASSERT_TRUE(CompareMatrices(X.matrix(), g.X_BE.matrix(), 1e-9));
      ASSERT_TRUE(CompareMatrices(g.X_BE.translation(), X_BC.translation(), 0.0));
      // The finger axis is along a cube axis within the misalignment bound.
      double best = 0;
      for (int i = 0; i < 3; ++i)
        best = std::max(best, std::abs(X.linear().col(0).dot(X_BC.linear().col(i))));
      EXPECT_GE(best, std::cos(g.misalignment_rad) - 1e-12);
      EXPECT_LE(g.misalignment_rad, 10 * M_PI / 180 + 1e-12);
      if (g.kind == GraspKind::kTop) {
        top = true;
        EXPECT_TRUE(CompareMatrices(X.linear().col(2), Eigen::Vector3d(0, 0, -1), 1e-9));
      }
    }
    with_top += top ? 1 : 0;
  }
  // Most of the turntable is reachable from above (the far side is not).
  EXPECT_GT(with_top, 1000);
}

TEST(CubeGrasps, TopGraspsComeInFourYawsNinetyDegreesApart) {
  const LynxModel model = LynxModel::Al5d();
  // A block right in front of blue's arm, 0.2 m out, yaw 0.3 rad.
  const Eigen::Isometry3d X_BC = MakePose(RotZ(0.3), {0.2, 0.0, 0.02});
  CubeGraspOptions options;
  options.include_side_grasps = false;
  options.max_misalignment_rad = 0.0;
  const std::vector<CubeGrasp> grasps = FeasibleCubeGrasps(model, X_BC, options);
  ASSERT_FALSE(grasps.empty());
  for (const CubeGrasp& g : grasps) {
    const Eigen::Vector3d x = g.X_BE.linear().col(0);
    const double yaw = std::atan2(x.y(), x.x());
    EXPECT_NEAR(std::remainder(yaw - 0.3 - g.index * M_PI / 2, 2 * M_PI), 0.0, 1e-12);
  }
  // q5's range [-2.0, 1.5] spans 3.5 rad, so at least two of the four yaws
  // (pi/2 apart) are always within it.
  std::set<int> indices;
  for (const CubeGrasp& g : grasps) indices.insert(g.index);
  EXPECT_GE(indices.size(), 2u);
}

TEST(CubeGrasps, SideGraspOfADiagonalCubeIsMisaligned) {
  const LynxModel model = LynxModel::Al5d();
  // Radial approach along x; cube turned 45 degrees: the fingers would close
  // on its edges.
  const Eigen::Isometry3d X_BC = MakePose(RotZ(M_PI / 4), {0.30, 0.0, 0.02});
  CubeGraspOptions options;
  options.max_misalignment_rad = M_PI;  // keep everything, check the number
  int side = 0;
  for (const CubeGrasp& g : FeasibleCubeGrasps(model, X_BC, options)) {
    if (g.kind == GraspKind::kSide) {
      EXPECT_NEAR(g.misalignment_rad, M_PI / 4, 1e-12);
      ++side;
    }
  }
  EXPECT_GT(side, 0);
  options.max_misalignment_rad = 10 * M_PI / 180;
  for (const CubeGrasp& g : FeasibleCubeGrasps(model, X_BC, options)) {
    EXPECT_NE(g.kind, GraspKind::kSide);
  }
}

TEST(CubeGrasps, FarBlockOnlyFromTheSide) {
  const LynxModel model = LynxModel::Al5d();
  // 0.33 m out at table height: beyond the wrist's top-grasp reach, within
  // the side reach (the wrist centre sits 68 mm closer to the base).
  const Eigen::Isometry3d X_BC = MakePose(Eigen::Matrix3d::Identity(), {0.33, 0.0, 0.06});
  const std::vector<CubeGrasp> grasps = FeasibleCubeGrasps(model, X_BC);
  ASSERT_FALSE(grasps.empty());
  for (const CubeGrasp& g : grasps) EXPECT_EQ(g.kind, GraspKind::kSide);
}

TEST(CubeGrasps, TopGraspRotationPointsDownWithFingersAtTheYaw) {
  const Eigen::Matrix3d R = TopGraspRotation(0.3);
  EXPECT_TRUE(IsRotation(R, 1e-15));
  EXPECT_TRUE(CompareMatrices(R.col(2), Eigen::Vector3d(0, 0, -1), 0.0));
  EXPECT_TRUE(CompareMatrices(R.col(0), Eigen::Vector3d(std::cos(0.3), std::sin(0.3), 0), 1e-16));
}

TEST(CubeGrasps, UnreachableBlockHasNoGrasp) {
  const LynxModel model = LynxModel::Al5d();
  EXPECT_TRUE(
      FeasibleCubeGrasps(model, MakePose(Eigen::Matrix3d::Identity(), {0.6, 0, 0})).empty());
}

}  // namespace
}  // namespace lynxstack
