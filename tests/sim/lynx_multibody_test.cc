#include "lynx_multibody.h"

#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <gtest/gtest.h>

#include "lynxstack/core/forward_kinematics.h"
#include "lynxstack/core/random_stream.h"
#include "test_utils/compare_matrices.h"
#include "test_utils/random_configurations.h"

namespace lynxstack::sim::internal {
namespace {

using test::CompareMatrices;

struct BareWorld {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  btMultiBodyDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
};

// The multibody's link frames are the DH frames of lynxstack's FK, for both
// teams' bases, at 1000 seeded configurations.
TEST(LynxMultibody, LinkFramesMatchForwardKinematics) {
  BareWorld w;
  const LynxModel model = LynxModel::Al5d();
  for (const Team team : {Team::kRed, Team::kBlue}) {
    LynxMultibody arm(&w.world, model, team, 1, 1, 0, 0.5, 0.7, 0.003, 0.0005);
    RandomStream rng(team == Team::kRed ? 1 : 2);
    for (int trial = 0; trial < 1000; ++trial) {
      const JointVector q = test::RandomConfiguration(model, rng);
      const double s = rng.Uniform(0.0, 0.03);
      arm.SetConfiguration(q, s);
      const LynxFramePoses fk = ForwardKinematicsAllFrames(model, q);
      for (int link = 0; link < kNumArmJoints; ++link) {
        const Eigen::Isometry3d expected = X_WBase(team) * fk.X_BF[link + 1];
        ASSERT_TRUE(CompareMatrices(arm.LinkFramePose(link).matrix(), expected.matrix(), 1e-12))
            << "link " << link + 1 << " q = " << q.transpose();
      }
      // Fingers: inner faces at +/-(23 mm - s) along x_E, the pads' tips
      // 5 mm beyond the gripper centre along z_E.
      const Eigen::Isometry3d X_WE = X_WBase(team) * fk.X_BF[kNumArmJoints];
      const ArmGeometry& g = arm.geometry();
      for (const int finger : {kLeftFinger, kRightFinger}) {
        const double sign = finger == kLeftFinger ? 1.0 : -1.0;
        const Eigen::Vector3d p_E = X_WE.inverse() * arm.ColliderPose(finger).translation();
        EXPECT_NEAR(sign * p_E.x() - g.finger.half_extents.x(), 0.023 - s, 1e-12);
        EXPECT_NEAR(p_E.z() + g.finger.half_extents.z(), 0.005, 1e-12);
        EXPECT_NEAR(p_E.y(), 0.0, 1e-12);
      }
      const ArmState state = arm.State();
      EXPECT_TRUE(CompareMatrices(state.q, q, 1e-15));
      EXPECT_NEAR(state.gripper_mm, 30.0 - s / 0.03 * 45.0, 1e-9);
    }
  }
}

TEST(LynxMultibody, GripperCommandMapsToFingerTravel) {
  // The course: s = (30 - g) / 45 * 30 mm.
  EXPECT_DOUBLE_EQ(LynxMultibody::FingerTravelForCommand(30.0), 0.0);
  EXPECT_NEAR(LynxMultibody::FingerTravelForCommand(-15.0), 0.030, 1e-15);
  EXPECT_NEAR(LynxMultibody::FingerTravelForCommand(-5.0), 0.035 / 1.5, 1e-15);
  for (double g = -15; g <= 30; g += 0.5) {
    EXPECT_NEAR(LynxMultibody::CommandForFingerTravel(LynxMultibody::FingerTravelForCommand(g)), g,
                1e-12);
  }
}

}  // namespace
}  // namespace lynxstack::sim::internal
