#include "lynxstack/core/course_world.h"

#include <cmath>

#include "lynxstack/core/demand.h"
#include "lynxstack/core/geometry.h"

namespace lynxstack {

const char* ToString(Team team) { return team == Team::kRed ? "red" : "blue"; }

const char* ToString(BlockKind kind) { return kind == BlockKind::kStatic ? "static" : "dynamic"; }

const char* ToString(PlatformKind kind) {
  switch (kind) {
    case PlatformKind::kStaticA:
      return "static_a";
    case PlatformKind::kStaticB:
      return "static_b";
    case PlatformKind::kGoal:
      return "goal";
  }
  return "unknown";
}

Eigen::Isometry3d X_WBase(Team team) {
  return team == Team::kRed ? MakePose(Eigen::Matrix3d::Identity(), {-0.2, -0.2, 0.0})
                            : MakePose(RotZ(M_PI), {0.2, 0.2, 0.0});
}

const std::array<Platform, 6>& CoursePlatforms() {
  // docs/COURSE.md, "The world": blue side centres; red's are their negatives.
  static const std::array<Platform, 6> platforms = {{
      {PlatformKind::kStaticA, Team::kBlue, {-0.100, 0.250, 0.000}},
      {PlatformKind::kStaticB, Team::kBlue, {0.000, 0.375, 0.020}},
      {PlatformKind::kGoal, Team::kBlue, {0.100, 0.500, 0.040}},
      {PlatformKind::kStaticA, Team::kRed, {0.100, -0.250, 0.000}},
      {PlatformKind::kStaticB, Team::kRed, {0.000, -0.375, 0.020}},
      {PlatformKind::kGoal, Team::kRed, {-0.100, -0.500, 0.040}},
  }};
  return platforms;
}

const Platform& FindPlatform(PlatformKind kind, Team team) {
  for (const Platform& p : CoursePlatforms()) {
    if (p.kind == kind && p.team == team) return p;
  }
  LYNX_DEMAND(false && "every (kind, team) pair has a platform");
  return CoursePlatforms().front();  // not reached
}

std::optional<BlockIdentity> ParseBlockName(const std::string& name) {
  const auto parse_number = [&name](std::size_t prefix, int max) -> int {
    if (name.size() <= prefix || name.size() > prefix + 1) return 0;
    const char c = name[prefix];
    const int n = c - '0';
    return (c >= '1' && c <= '9' && n <= max) ? n : 0;
  };
  static const std::string kStatic = "cube_static";
  static const std::string kDynamic = "cube_dynamic";
  if (name.compare(0, kStatic.size(), kStatic) == 0) {
    const int n = parse_number(kStatic.size(), course::kNumStaticBlocks);
    if (n == 0) return std::nullopt;
    return BlockIdentity{BlockKind::kStatic, n, n % 2 == 1 ? Team::kBlue : Team::kRed};
  }
  if (name.compare(0, kDynamic.size(), kDynamic) == 0) {
    const int n = parse_number(kDynamic.size(), course::kNumDynamicBlocks);
    if (n == 0) return std::nullopt;
    return BlockIdentity{BlockKind::kDynamic, n, std::nullopt};
  }
  return std::nullopt;
}

std::string BlockName(BlockKind kind, int number) {
  return std::string(kind == BlockKind::kStatic ? "cube_static" : "cube_dynamic") +
         std::to_string(number);
}

std::vector<std::string> CourseBlockNames() {
  std::vector<std::string> names;
  for (int i = 1; i <= course::kNumDynamicBlocks; ++i) {
    names.push_back(BlockName(BlockKind::kDynamic, i));
  }
  for (int i = 1; i <= course::kNumStaticBlocks; ++i) {
    names.push_back(BlockName(BlockKind::kStatic, i));
  }
  return names;
}

}  // namespace lynxstack
