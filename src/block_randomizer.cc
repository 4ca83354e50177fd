#include "lynxstack/core/block_randomizer.h"

#include <array>
#include <cmath>

#include "lynxstack/core/geometry.h"
#include "lynxstack/core/random_stream.h"

namespace lynxstack {
namespace {

// block_randomizer.py's get_random_pose: position noise in x then y, roll and
// pitch multiples of pi/2, then yaw.
Eigen::Isometry3d RandomPose(RandomStream& rng, const Eigen::Vector2d& nominal_xy,
                             double perturbation_m) {
  const double dx = rng.Uniform(-perturbation_m, perturbation_m);
  const double dy = rng.Uniform(-perturbation_m, perturbation_m);
  const double roll = double(rng.UniformIndex(4)) * M_PI / 2;
  const double pitch = double(rng.UniformIndex(4)) * M_PI / 2;
  const double yaw = rng.Uniform(0.0, M_PI);
  return MakePose(RotationFromRollPitchYaw(roll, pitch, yaw),
                  {nominal_xy.x() + dx, nominal_xy.y() + dy, course::kDropHeightM});
}

}  // namespace

std::vector<BlockState> RandomizeBlocks(std::uint64_t seed) {
  RandomStream rng(seed);
  std::vector<BlockState> blocks;

  const std::array<Eigen::Vector2d, 5> turntable_nominal = {
      {{-0.06, 0.0}, {0.06, 0.0}, {0.0, 0.06}, {0.0, -0.06}, {0.0, 0.0}}};
  for (int i = 0; i < course::kNumDynamicBlocks; ++i) {
    blocks.push_back(
        {BlockName(BlockKind::kDynamic, i + 1), RandomPose(rng, turntable_nominal[i], 0.018)});
  }

  std::vector<Eigen::Vector2d> slots_a = {
      {-0.125, 0.275}, {-0.075, 0.275}, {-0.125, 0.225}, {-0.075, 0.225}};
  std::vector<Eigen::Vector2d> slots_b = {
      {-0.025, 0.400}, {-0.025, 0.350}, {0.025, 0.400}, {0.025, 0.350}};
  rng.Shuffle(slots_a);
  rng.Shuffle(slots_b);
  const std::array<Eigen::Vector2d, 4> chosen = {slots_a[0], slots_a[1], slots_b[0], slots_b[1]};
  const Eigen::Isometry3d X_mirror = MakePose(RotZ(M_PI), Eigen::Vector3d::Zero());
  for (int i = 0; i < 4; ++i) {
    const Eigen::Isometry3d X_blue = RandomPose(rng, chosen[i], 0.013);
    blocks.push_back({BlockName(BlockKind::kStatic, 2 * i + 1), X_blue});
    blocks.push_back({BlockName(BlockKind::kStatic, 2 * i + 2), X_mirror * X_blue});
  }
  return blocks;
}

std::optional<double> SupportTopZ(const Eigen::Vector2d& p_W) {
  if (p_W.norm() <= course::kTurntableRadiusM) return course::kTurntableTopZM;
  const double half = 0.5 * course::kPlatformSizeM;
  for (const Platform& platform : CoursePlatforms()) {
    const Eigen::Vector2d d = p_W - platform.top_center_W.head<2>();
    if (std::abs(d.x()) <= half && std::abs(d.y()) <= half) {
      return platform.top_center_W.z();
    }
  }
  return std::nullopt;
}

std::optional<Eigen::Isometry3d> IdealRestingPose(const Eigen::Isometry3d& X_W_spawn) {
  const std::optional<double> top = SupportTopZ(X_W_spawn.translation().head<2>());
  if (!top) return std::nullopt;
  Eigen::Isometry3d X = X_W_spawn;
  X.translation().z() = *top + 0.5 * course::kBlockEdgeM;
  return X;
}

std::vector<BlockState> IdealRestingLayout(const std::vector<BlockState>& spawned) {
  std::vector<BlockState> rested = spawned;
  for (BlockState& block : rested) {
    if (const auto X = IdealRestingPose(block.X_WB)) block.X_WB = *X;
  }
  return rested;
}

}  // namespace lynxstack
