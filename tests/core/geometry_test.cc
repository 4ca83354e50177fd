#include "lynxstack/core/geometry.h"

#include <gtest/gtest.h>

#include <cmath>

#include "lynxstack/core/random_stream.h"
#include "test_utils/compare_matrices.h"

namespace lynxstack {
namespace {

using test::CompareMatrices;

TEST(Geometry, RollPitchYawMatchesComposition) {
  const Eigen::Matrix3d R = RotationFromRollPitchYaw(0.1, -0.2, 0.3);
  EXPECT_TRUE(CompareMatrices(R, RotZ(0.3) * RotY(-0.2) * RotX(0.1), 1e-15));
  // Rz(pi/2) takes x to y.
  EXPECT_TRUE(
      CompareMatrices(RotZ(M_PI / 2) * Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), 1e-15));
}

TEST(Geometry, NearestRotationIsAProperRotationAndFixesRotations) {
  RandomStream rng(1);
  for (int i = 0; i < 1000; ++i) {
    Eigen::Quaterniond q(rng.Gaussian(), rng.Gaussian(), rng.Gaussian(), rng.Gaussian());
    const Eigen::Matrix3d R = q.normalized().toRotationMatrix();
    EXPECT_TRUE(CompareMatrices(NearestRotation(R), R, 1e-14));
    Eigen::Matrix3d noisy = R;
    for (int k = 0; k < 9; ++k) noisy(k / 3, k % 3) += 1e-3 * rng.Gaussian();
    const Eigen::Matrix3d fixed = NearestRotation(noisy);
    EXPECT_TRUE(IsRotation(fixed, 1e-12));
    EXPECT_LT(RotationAngleBetween(fixed, R), 1e-2);
  }
}

TEST(Geometry, RotationAngleBetweenIsAccurateNearZeroAndPi) {
  for (const double angle : {1e-10, 1e-5, 0.3, M_PI / 2, M_PI - 1e-6, M_PI}) {
    const Eigen::Matrix3d R =
        Eigen::AngleAxisd(angle, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    EXPECT_NEAR(RotationAngleBetween(Eigen::Matrix3d::Identity(), R), angle, 1e-12 + 1e-9 * angle);
  }
}

TEST(Geometry, IsRotationRejectsReflectionsAndNaN) {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  EXPECT_TRUE(IsRotation(R, 1e-12));
  R(0, 0) = -1;
  EXPECT_FALSE(IsRotation(R, 1e-12));
  R(0, 0) = std::nan("");
  EXPECT_FALSE(IsRotation(R, 1e-12));
}

TEST(Geometry, WrapToPi) {
  EXPECT_DOUBLE_EQ(WrapToPi(M_PI), M_PI);
  EXPECT_DOUBLE_EQ(WrapToPi(-M_PI), M_PI);
  EXPECT_NEAR(WrapToPi(3 * M_PI / 2), -M_PI / 2, 1e-15);
  EXPECT_NEAR(WrapToPi(-7.0), -7.0 + 2 * M_PI, 1e-15);
  // Every path agrees with the definition: the representative in (-pi, pi].
  for (const double a : {3 * M_PI, -3 * M_PI, 5 * M_PI + 0.1, -5 * M_PI - 0.1, 1e6, -1e6,
                         M_PI + 1e-15, -M_PI - 1e-15}) {
    const double w = WrapToPi(a);
    EXPECT_GT(w, -M_PI) << a;
    EXPECT_LE(w, M_PI) << a;
    EXPECT_NEAR(std::remainder(w - a, 2 * M_PI), 0.0, 1e-9) << a;
  }
}

TEST(RandomStream, SameSeedSameStreamAndUnbiasedIndex) {
  RandomStream a(42), b(42);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.Uniform01(), b.Uniform01());
  // 4 buckets, 40,000 draws: each count is Binomial(40000, 1/4), sd ~ 87.
  RandomStream rng(9);
  int counts[4] = {0, 0, 0, 0};
  for (int i = 0; i < 40000; ++i) ++counts[rng.UniformIndex(4)];
  for (const int c : counts) EXPECT_NEAR(c, 10000, 5 * 87);
  // Gaussian: mean 0, variance 1 to within 5 standard errors.
  double sum = 0, sum2 = 0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const double g = rng.Gaussian();
    sum += g;
    sum2 += g * g;
  }
  EXPECT_NEAR(sum / n, 0.0, 5 / std::sqrt(n));
  EXPECT_NEAR(sum2 / n, 1.0, 5 * std::sqrt(2.0 / n));
}

}  // namespace
}  // namespace lynxstack
