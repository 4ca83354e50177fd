// The one on-the-table test (estimators/on_table.h, internal) that the fit
// and the tracker share: blocks standing still, even with a bad frame, are
// not on the table; blocks that travel or only turn on it are.
#include "on_table.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "lynxstack/estimators/turntable_model.h"
#include "yaw_mod_quarter.h"

namespace lynxstack::estimators::internal {
namespace {

struct Samples {
  std::vector<double> t_s;
  std::vector<Eigen::Vector3d> p_W;
  std::vector<double> yaw_rad;
};

using lynxstack::test::YawModQuarter;

// 30 samples over 1 s of a block at radius r_m on a table turning at
// omega, with Gaussian noise of sigma_m and sigma_rad (the camera preset's
// order: 1 mm, 1 degree). Its yaw starts at 1.2 rad, 0.37 rad short of the
// cube's quarter-turn wrap, so a turning block crosses it.
Samples OnCircle(double omega, double r_m, double sigma_m, double sigma_rad, std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Samples s;
  for (int k = 0; k < 30; ++k) {
    const double t = k / 29.0, a = 0.4 + omega * t;
    s.t_s.push_back(t);
    s.p_W.push_back({r_m * std::cos(a) + sigma_m * n(rng), r_m * std::sin(a) + sigma_m * n(rng),
                     0.06 + sigma_m * n(rng)});
    s.yaw_rad.push_back(YawModQuarter(1.2 + omega * t + sigma_rad * n(rng)));
  }
  return s;
}

constexpr double kSigmaM = 0.001, kSigmaRad = M_PI / 180;

TEST(IsOnTable, StillBlocksAreNotOnTheTable) {
  std::mt19937 rng(1);
  const TurntableFitOptions options;
  for (int i = 0; i < 1000; ++i) {
    const Samples s = OnCircle(0.0, 0.08, kSigmaM, kSigmaRad, rng);
    EXPECT_FALSE(IsOnTable(s.t_s, s.p_W, s.yaw_rad, options)) << i;
  }
}

TEST(IsOnTable, OneBadFrameDoesNotMakeAStillBlockMove) {
  // A sample 5 cm off (a misdetection) and a yaw flipped by 40 degrees:
  // the largest travel from the first sample would be 5 cm and the last
  // yaw less the first 0.7 rad, but a tenth of the samples may be outliers.
  std::mt19937 rng(2);
  const TurntableFitOptions options;
  for (const int k : {0, 14, 29}) {
    Samples s = OnCircle(0.0, 0.05, kSigmaM, kSigmaRad, rng);
    s.p_W[k].x() += 0.05;
    s.yaw_rad[k] = YawModQuarter(s.yaw_rad[k] + 0.7);
    EXPECT_FALSE(IsOnTable(s.t_s, s.p_W, s.yaw_rad, options)) << "bad frame " << k;
  }
}

TEST(IsOnTable, BlocksThatTravelOrTurnAreOnTheTable) {
  std::mt19937 rng(3);
  const TurntableFitOptions options;
  // At the course's slowest rate (0.3 rad/s, either way) a block 50 mm out
  // travels an arc of 15 mm in a second; twice the 90th percentile of its
  // distances from the median is then 0.9 of that, 13.5 mm: more than
  // min_motion_m = 10 mm by 3.5 noise sigmas.
  for (const double omega : {-0.3, 0.3, -1.0, 1.0}) {
    const Samples s = OnCircle(omega, 0.05, kSigmaM, kSigmaRad, rng);
    EXPECT_TRUE(IsOnTable(s.t_s, s.p_W, s.yaw_rad, options)) << omega;
  }
  // At the centre it does not travel, but it turns 0.5 rad: on the table
  // by its yaw only, and not if yaw is not used.
  const Samples centre = OnCircle(0.5, 0.0, kSigmaM, kSigmaRad, rng);
  EXPECT_TRUE(IsOnTable(centre.t_s, centre.p_W, centre.yaw_rad, options));
  TurntableFitOptions no_yaw;
  no_yaw.use_yaw = false;
  EXPECT_FALSE(IsOnTable(centre.t_s, centre.p_W, centre.yaw_rad, no_yaw));
}

// 5 mm of noise spreads a still block's samples by 21 mm (twice the 90th
// percentile of Rayleigh(5 mm)): past min_motion_m, but not past the 6
// sigmas required once the fit is told of the noise. A block on the table
// is still found by its turn.
TEST(IsOnTable, NoiseAloneDoesNotMoveAStillBlockOnceTheSigmaIsKnown) {
  std::mt19937 rng(5);
  TurntableFitOptions nominal, told;
  told.position_sigma_m = 0.005;
  int moved_nominal = 0;
  for (int i = 0; i < 1000; ++i) {
    const Samples s = OnCircle(0.0, 0.08, 0.005, kSigmaRad, rng);
    EXPECT_FALSE(IsOnTable(s.t_s, s.p_W, s.yaw_rad, told)) << i;
    moved_nominal += IsOnTable(s.t_s, s.p_W, s.yaw_rad, nominal);
  }
  EXPECT_GT(moved_nominal, 900);
  for (const double omega : {-0.3, 0.3, 1.0}) {
    for (const double r_m : {0.0, 0.05, 0.09}) {
      const Samples s = OnCircle(omega, r_m, 0.005, kSigmaRad, rng);
      EXPECT_TRUE(IsOnTable(s.t_s, s.p_W, s.yaw_rad, told)) << omega << " " << r_m;
    }
  }
}

TEST(IsOnTable, TurnsPastTheQuarterTurnWrapCount) {
  // 1 rad/s for 1 s from 1.2 rad crosses the pi/2 wrap of the cube's yaw;
  // unwrapped, it turns 1 rad, not the 1 - pi/2 a naive difference gives.
  std::mt19937 rng(4);
  const Samples s = OnCircle(1.0, 0.0, 0.0, 0.0, rng);
  TurntableFitOptions options;
  options.min_motion_yaw_rad = 0.9;
  EXPECT_TRUE(IsOnTable(s.t_s, s.p_W, s.yaw_rad, options));
  options.min_motion_yaw_rad = 1.1;
  EXPECT_FALSE(IsOnTable(s.t_s, s.p_W, s.yaw_rad, options));
}

}  // namespace
}  // namespace lynxstack::estimators::internal
