#include "lynxstack/core/inverse_kinematics.h"

#include <gtest/gtest.h>

#include <cmath>

#include "lynxstack/core/forward_kinematics.h"
#include "lynxstack/core/geometry.h"
#include "lynxstack/core/random_stream.h"
#include "test_utils/compare_matrices.h"
#include "test_utils/random_configurations.h"

namespace lynxstack {
namespace {

using test::CompareMatrices;

// The invariant every IK answer must satisfy: each solution is finite, within
// the limits, and its FK is the reported reached pose.
::testing::AssertionResult SolutionsReachReportedPose(const LynxModel& model, const IkResult& ik,
                                                      double tol_m, double tol_rad) {
  for (const JointVector& q : ik.solutions) {
    if (!q.allFinite()) return ::testing::AssertionFailure() << "non-finite q";
    if (!model.WithinLimits(q)) {
      return ::testing::AssertionFailure() << "outside limits: " << q.transpose();
    }
    const Eigen::Isometry3d X = EndEffectorPose(model, q);
    const double dp = (X.translation() - ik.X_BE_reached.translation()).norm();
    const double dR = RotationAngleBetween(X.linear(), ik.X_BE_reached.linear());
    if (dp > tol_m || dR > tol_rad) {
      return ::testing::AssertionFailure() << "FK(q) misses the reached pose by " << dp << " m, "
                                           << dR << " rad at q = " << q.transpose();
    }
  }
  return ::testing::AssertionSuccess();
}

// 10,000 seeded poses that are reachable by construction (FK of a random
// configuration within the limits). Tolerances: FK of the solution is
// recomputed through five 4x4 products of O(0.3 m) entries; rounding is
// ~1e-15 m per product, and atan2/acos near the workspace boundary lose at
// most ~half the digits in c3 (hence 1e-9 m, 1e-9 rad, as the issue asks).
TEST(InverseKinematics, RoundTripsTenThousandReachablePoses) {
  const LynxModel model = LynxModel::Al5d();
  RandomStream rng(520);
  int found_original = 0;
  const int kPoses = 10000;
  for (int trial = 0; trial < kPoses; ++trial) {
    const JointVector q_true = test::RandomConfiguration(model, rng);
    const Eigen::Isometry3d X = EndEffectorPose(model, q_true);
    const IkResult ik = SolveIk(model, X);
    ASSERT_EQ(ik.status, IkStatus::kExact) << q_true.transpose() << " " << ik.message;
    ASSERT_GE(ik.solutions.size(), 1u);
    ASSERT_LE(ik.solutions.size(), 2u);
    ASSERT_LE(ik.orientation_error_rad, 1e-9);
    ASSERT_TRUE(CompareMatrices(ik.X_BE_reached.matrix(), X.matrix(), 1e-9));
    ASSERT_TRUE(SolutionsReachReportedPose(model, ik, 1e-9, 1e-9));
    for (const JointVector& q : ik.solutions) {
      if ((q - q_true).norm() < 1e-6) {
        ++found_original;
        break;
      }
    }
  }
  // Completeness: the configuration the pose came from is always among the
  // solutions (the elbow branches are the only other candidates).
  EXPECT_EQ(found_original, kPoses);
}

TEST(InverseKinematics, SolutionsSortedByDistanceToReference) {
  const LynxModel model = LynxModel::Al5d();
  RandomStream rng(7);
  for (int trial = 0; trial < 1000; ++trial) {
    const JointVector q_true = test::RandomConfiguration(model, rng);
    IkOptions options;
    options.q_reference = test::RandomConfiguration(model, rng);
    const IkResult ik = SolveIk(model, EndEffectorPose(model, q_true), options);
    for (std::size_t i = 1; i < ik.solutions.size(); ++i) {
      EXPECT_LE((ik.solutions[i - 1] - *options.q_reference).norm(),
                (ik.solutions[i] - *options.q_reference).norm());
    }
  }
}

// Random orientations at reachable positions: mostly not reachable exactly.
// The reached approach axis must be the in-plane direction closest to the
// target's, checked against a fine sampling of the plane.
TEST(InverseKinematics, ProjectsUnreachableOrientationsToClosest) {
  const LynxModel model = LynxModel::Al5d();
  RandomStream rng(11);
  int approximate = 0, exact = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Eigen::Vector3d p =
        EndEffectorPose(model, test::RandomConfiguration(model, rng)).translation();
    const Eigen::Quaterniond quat(rng.Gaussian(), rng.Gaussian(), rng.Gaussian(), rng.Gaussian());
    const Eigen::Isometry3d X = MakePose(quat.normalized().toRotationMatrix(), p);
    const IkResult ik = SolveIk(model, X);
    if (ik.status == IkStatus::kInvalidInput) FAIL() << ik.message;
    ASSERT_TRUE(SolutionsReachReportedPose(model, ik, 1e-9, 1e-9));
    EXPECT_TRUE(CompareMatrices(ik.X_BE_reached.translation(), p, 0.0));
    EXPECT_NEAR(ik.orientation_error_rad,
                RotationAngleBetween(X.linear(), ik.X_BE_reached.linear()), 1e-12);
    if (ik.status == IkStatus::kApproximate) ++approximate;
    if (ik.status == IkStatus::kExact) ++exact;
    const Eigen::Vector3d z_target = X.linear().col(2);
    const Eigen::Vector3d z_reached = ik.X_BE_reached.linear().col(2);
    const Eigen::Vector3d e_r = Eigen::Vector3d(p.x(), p.y(), 0).normalized();
    // The reached axis lies in the arm's plane...
    EXPECT_NEAR(z_reached.dot(Eigen::Vector3d::UnitZ().cross(e_r)), 0.0, 1e-12);
    // ...and no sampled in-plane direction is closer to the target's axis.
    for (int k = 0; k < 720; ++k) {
      const double a = k * M_PI / 360;
      const Eigen::Vector3d d = std::cos(a) * e_r + std::sin(a) * Eigen::Vector3d::UnitZ();
      EXPECT_GE(z_reached.dot(z_target), d.dot(z_target) - 1e-12);
    }
  }
  // A random orientation is reachable with probability zero. Many projected
  // targets move the wrist centre out of reach (about 80 % here), so only a
  // floor on the number of approximate answers is asserted: enough to mean
  // the checks above ran on hundreds of cases.
  EXPECT_EQ(exact, 0);
  EXPECT_GT(approximate, 200);
}

TEST(InverseKinematics, UnreachablePositionsGiveNoSolutionAndNoNaN) {
  const LynxModel model = LynxModel::Al5d();
  const double reach =
      model.upper_arm_length_m() + model.forearm_length_m() + model.wrist_to_tool_m();
  RandomStream rng(3);
  for (int trial = 0; trial < 1000; ++trial) {
    // Beyond full extension from the shoulder, in any direction.
    Eigen::Vector3d dir(rng.Gaussian(), rng.Gaussian(), rng.Gaussian());
    dir.normalize();
    const Eigen::Vector3d p =
        Eigen::Vector3d(0, 0, model.base_height_m()) + dir * (reach + 0.01 + rng.Uniform01());
    const Eigen::Quaterniond quat(rng.Gaussian(), rng.Gaussian(), rng.Gaussian(), rng.Gaussian());
    const IkResult ik = SolveIk(model, MakePose(quat.normalized().toRotationMatrix(), p));
    EXPECT_EQ(ik.status, IkStatus::kUnreachable);
    EXPECT_TRUE(ik.solutions.empty());
    EXPECT_FALSE(ik.message.empty());
    EXPECT_TRUE(ik.X_BE_reached.matrix().allFinite());
  }
}

TEST(InverseKinematics, OutsideJointLimitsIsUnreachable) {
  const LynxModel model = LynxModel::Al5d();
  // Straight behind the base (azimuth pi): q1 would be +/-pi, beyond +/-1.4,
  // and reaching back over the base needs q1 = 0 with the shoulder far past
  // its -1.2 limit.
  const Eigen::Isometry3d X = MakePose(RotY(M_PI / 2) * RotZ(0.0), {-0.25, 0.0, 0.05});
  const IkResult ik = SolveIk(model, X);
  EXPECT_EQ(ik.status, IkStatus::kUnreachable);
  EXPECT_TRUE(ik.solutions.empty());
}

TEST(InverseKinematics, RejectsInvalidTargets) {
  const LynxModel model = LynxModel::Al5d();
  Eigen::Isometry3d X = EndEffectorPose(model, JointVector::Zero());
  X.translation().x() = std::nan("");
  EXPECT_EQ(SolveIk(model, X).status, IkStatus::kInvalidInput);
  X = EndEffectorPose(model, JointVector::Zero());
  X.linear() *= 1.1;  // not orthonormal
  EXPECT_EQ(SolveIk(model, X).status, IkStatus::kInvalidInput);
  X = EndEffectorPose(model, JointVector::Zero());
  X.linear().col(0) *= -1.0;  // a reflection
  EXPECT_EQ(SolveIk(model, X).status, IkStatus::kInvalidInput);
}

TEST(InverseKinematics, TargetOnBaseAxis) {
  const LynxModel model = LynxModel::Al5d();
  // A configuration that puts the gripper centre on the base z axis: in the
  // arm plane r = a3 cos(q2 + q3) + d5 cos(q2 + q3 + q4) (with q2 = 0), so
  // q4 = acos(-a3 cos(q3) / d5) - q3 gives r = 0.
  const double q3 = 1.3;
  const double q4 =
      std::acos(-model.forearm_length_m() * std::cos(q3) / model.wrist_to_tool_m()) - q3;
  JointVector q_true;
  q_true << 0.0, 0.0, q3, q4, 0.4;
  ASSERT_TRUE(model.WithinLimits(q_true));
  const Eigen::Isometry3d X = EndEffectorPose(model, q_true);
  ASSERT_LT(X.translation().head<2>().norm(), 1e-15);
  const IkResult ik = SolveIk(model, X);
  EXPECT_TRUE(ik.on_base_axis);
  ASSERT_EQ(ik.status, IkStatus::kExact);
  ASSERT_TRUE(SolutionsReachReportedPose(model, ik, 1e-9, 1e-9));
  bool found = false;
  for (const JointVector& q : ik.solutions) found |= (q - q_true).norm() < 1e-6;
  EXPECT_TRUE(found);
}

}  // namespace
}  // namespace lynxstack
