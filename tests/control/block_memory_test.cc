// The block memory under sensing noise (block_memory.h): at the camera's
// nominal 1 mm nothing changes; told of a noisier camera (5 mm per axis, the
// hardening issue's fault, with the 4 mm the turntable tracker settles on),
// still blocks stay on their platforms, a carried block stays held, and a
// real drop or a block that really leaves is still seen within a few samples.
// Each noisy case is also run at the nominal noise, where the defect shows.

#include "lynxstack/control/belief/block_memory.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "lynxstack/control/belief/arm_history.h"
#include "lynxstack/core/block_randomizer.h"
#include "lynxstack/core/course_world.h"
#include "lynxstack/core/forward_kinematics.h"

namespace lynxstack::control {
namespace {

constexpr double kTrueSigmaM = 0.005;  // the noise fault's camera
constexpr double kToldSigmaM = 0.004;  // what the tracker settles on for it
constexpr double kFramePeriodS = 1.0 / 30.0;

Eigen::Vector3d Noise(std::mt19937_64& rng, double sigma_m) {
  std::normal_distribution<double> n(0.0, sigma_m);
  return {n(rng), n(rng), n(rng)};
}

TEST(BlockMemory, ANoiseAtOrBelowTheNominalChangesNothing) {
  BlockMemory memory(Team::kRed);
  EXPECT_EQ(memory.noise_ratio(), 1.0);
  EXPECT_EQ(memory.confirm_samples(), 1);
  for (const double sigma : {0.0, 0.0005, 0.001, std::nan(""), -1.0}) {
    memory.set_position_sigma_m(sigma);
    EXPECT_EQ(memory.noise_ratio(), 1.0) << sigma;
    EXPECT_EQ(memory.confirm_samples(), 1) << sigma;
  }
  memory.set_position_sigma_m(0.004);
  EXPECT_DOUBLE_EQ(memory.noise_ratio(), 4.0);
  EXPECT_EQ(memory.confirm_samples(), 4);
  memory.set_position_sigma_m(0.0041);
  EXPECT_EQ(memory.confirm_samples(), 5);
}

// Frames of every own static block at rest (the course's spawn, settled),
// each sample with noise; returns how many (block, frame) pairs after the
// first five frames put a block anywhere but its platform.
int StaticsMisplaced(std::uint64_t seed, double told_sigma_m, std::mt19937_64& rng) {
  const LynxModel model = LynxModel::Al5d();
  BlockMemory memory(Team::kRed);
  memory.set_position_sigma_m(told_sigma_m);
  ArmHistory history;
  int misplaced = 0;
  for (int k = 0; k < 300; ++k) {
    Observation o;
    o.t_s = k * kFramePeriodS;
    for (const BlockState& b : RandomizeBlocks(seed)) {
      if (b.name.find("dynamic") != std::string::npos) continue;
      std::optional<Eigen::Isometry3d> X_WB = IdealRestingPose(b.X_WB);
      X_WB->translation() += Noise(rng, kTrueSigmaM);
      o.blocks.push_back({b.name, o.t_s, *X_WB});
    }
    history.Add(o.t_s, o.own.q);
    memory.Update(o, model, history, false);
    if (k < 5) continue;
    for (const RememberedBlock& b : memory.blocks()) {
      if (b.owner != Team::kRed) continue;
      misplaced += b.place != BlockPlace::kOwnStaticA && b.place != BlockPlace::kOwnStaticB;
    }
  }
  return misplaced;
}

// 20 layouts, 4 own statics, 295 frames each: 23600 classifications.
TEST(BlockMemory, StillBlocksStayOnTheirPlatformsUnderFiveMillimetresOfNoise) {
  std::mt19937_64 rng(5);
  int told = 0, nominal = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    told += StaticsMisplaced(seed, kToldSigmaM, rng);
    nominal += StaticsMisplaced(seed, 0.001, rng);
  }
  EXPECT_EQ(told, 0);
  // One sample in six falls below the nominal band (5 mm under the resting
  // height: one sigma): the defect the noise-aware memory removes.
  EXPECT_GT(nominal, 23600 / 10);
}

struct Carry {
  int frames_held = 0;  // frames the block was seen held, while it was
  int frames_carried = 0;
  int frames_to_see_drop = -1;  // after it fell out, until it was not held
};

// The arm at rest at q (its set-point, so the history is exact) with the
// gripper closed on a block 6 mm off its centre, 150 frames; then the block
// falls out (free fall from the grip) and the gripper stays closed.
Carry CarryThenDrop(double told_sigma_m, std::mt19937_64& rng) {
  const LynxModel model = LynxModel::Al5d();
  BlockMemory memory(Team::kRed);
  memory.set_position_sigma_m(told_sigma_m);
  ArmHistory history;
  JointVector q;
  q << 0.3, 0.2, 0.4, 0.5, -0.2;
  const Eigen::Isometry3d X_WE = X_WBase(Team::kRed) * EndEffectorPose(model, q);
  Eigen::Isometry3d X_EC = Eigen::Isometry3d::Identity();
  X_EC.translation() = Eigen::Vector3d(0.004, 0.0, 0.0045);
  Carry c;
  for (int k = 0; k < 200; ++k) {
    Observation o;
    o.t_s = k * kFramePeriodS;
    o.own.q = q;
    Eigen::Isometry3d X_WB = X_WE * X_EC;
    const double fall_s = (k - 150) * kFramePeriodS;
    if (fall_s > 0) X_WB.translation().z() -= 0.5 * 9.81 * fall_s * fall_s;
    X_WB.translation() += Noise(rng, kTrueSigmaM);
    o.blocks.push_back({"cube_static1", o.t_s, X_WB});
    history.Add(o.t_s, q);
    memory.Update(o, model, history, true);
    const bool held = memory.Find("cube_static1")->place == BlockPlace::kHeld;
    if (k >= 5 && k <= 150) {
      ++c.frames_carried;
      c.frames_held += held;
    }
    if (k > 150 && !held && c.frames_to_see_drop < 0) c.frames_to_see_drop = k - 150;
  }
  return c;
}

TEST(BlockMemory, ACarriedBlockStaysHeldUnderNoiseAndItsDropIsSeen) {
  std::mt19937_64 rng(7);
  int held = 0, carried = 0, nominal_held = 0, nominal_carried = 0;
  for (int i = 0; i < 100; ++i) {
    const Carry c = CarryThenDrop(kToldSigmaM, rng);
    held += c.frames_held;
    carried += c.frames_carried;
    // Beyond the held distance (26 mm at 4 mm) after 3 frames of free fall
    // (49 mm), and seen on 4 in a row: 6 frames, a fifth of a second.
    EXPECT_GT(c.frames_to_see_drop, 0) << i;
    EXPECT_LE(c.frames_to_see_drop, 6) << i;
    const Carry n = CarryThenDrop(0.001, rng);
    nominal_held += n.frames_held;
    nominal_carried += n.frames_carried;
    // Beyond 15 mm after 2 frames (22 mm), seen at once.
    EXPECT_GT(n.frames_to_see_drop, 0) << i;
    EXPECT_LE(n.frames_to_see_drop, 2) << i;
  }
  EXPECT_EQ(held, carried);
  // At the nominal noise a sample beyond 15 mm (one in ten here) lets go.
  EXPECT_LT(nominal_held, nominal_carried * 97 / 100);
}

// Where a block came to rest, judged against its target: the latest sample
// at the nominal noise; noisier, nothing until the mean has noise_ratio^2
// samples, and then the mean. After 20 frames the mean has 20 samples
// unless one beyond 18 mm of it (3.6 of the true sigmas: 0.5 % of samples,
// 9 % of cases) restarted it; with 20, its deviation is 5 mm / sqrt(20) =
// 1.1 mm per axis, so it is within 3 mm of the truth (2.7 of them in 3-D)
// in 93 % of cases. One sample is, in 7 %.
TEST(BlockMemory, ARestingCentreIsTheMeanOnceItHasEnoughSamples) {
  const LynxModel model = LynxModel::Al5d();
  std::mt19937_64 rng(9);
  BlockState red_static;
  for (const BlockState& b : RandomizeBlocks(3)) {
    if (b.name.find("static") != std::string::npos && ParseBlockName(b.name)->owner == Team::kRed)
      red_static = b;
  }
  const Eigen::Isometry3d X_WB_true = *IdealRestingPose(red_static.X_WB);
  int with_mean = 0, within = 0, latest_within = 0;
  for (int i = 0; i < 200; ++i) {
    BlockMemory nominal(Team::kRed), told(Team::kRed);
    told.set_position_sigma_m(kToldSigmaM);
    ArmHistory history;
    for (int k = 0; k < 20; ++k) {
      Observation o;
      o.t_s = k * kFramePeriodS;
      Eigen::Isometry3d X_WB = X_WB_true;
      X_WB.translation() += Noise(rng, kTrueSigmaM);
      o.blocks.push_back({red_static.name, o.t_s, X_WB});
      history.Add(o.t_s, o.own.q);
      nominal.Update(o, model, history, false);
      told.Update(o, model, history, false);
      const RememberedBlock& n = nominal.blocks().front();
      ASSERT_TRUE(nominal.RestingCentreB(n).has_value());
      EXPECT_EQ(*nominal.RestingCentreB(n), n.X_BC.translation());
      const RememberedBlock& b = told.blocks().front();
      if (k >= 5) {
        EXPECT_TRUE(b.place == BlockPlace::kOwnStaticA || b.place == BlockPlace::kOwnStaticB);
      }
      const std::optional<Eigen::Vector3d> p = told.RestingCentreB(b);
      EXPECT_EQ(p.has_value(), b.samples_in_mean_B >= 16) << k;
      if (k == 19) {
        const Eigen::Vector3d truth = told.X_BW() * X_WB_true.translation();
        with_mean += p.has_value();
        within += p && (*p - truth).norm() < 0.003;
        latest_within += (b.X_BC.translation() - truth).norm() < 0.003;
      }
    }
  }
  EXPECT_GT(with_mean, 200 * 80 / 100);
  EXPECT_GT(within, with_mean * 85 / 100);
  EXPECT_LT(latest_within, 200 * 20 / 100);
}

}  // namespace
}  // namespace lynxstack::control
