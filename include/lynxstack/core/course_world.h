#pragma once

// The MEAM 520 (Fall 2020) competition world of docs/COURSE.md, in SI units and the
// world frame W (origin at the turntable centre on the floor plane z = 0 of
// the course's world file, z up). Each robot's base frame is named by team:
// X_WBase(kBlue) is the pose of blue's base in W.

#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <string>
#include <vector>

namespace lynxstack {

enum class Team { kRed, kBlue };
enum class BlockKind { kStatic, kDynamic };
enum class PlatformKind { kStaticA, kStaticB, kGoal };

const char* ToString(Team team);
const char* ToString(BlockKind kind);
const char* ToString(PlatformKind kind);

namespace course {

inline constexpr double kBlockEdgeM = 0.020;
inline constexpr double kBlockMassKg = 0.0073;
inline constexpr double kGroundZM = -1.0;  // blocks that fall are out of play
inline constexpr double kTurntableRadiusM = 0.100;
inline constexpr double kTurntableTopZM = 0.050;
inline constexpr double kTurntableNominalRateRadPerS = 0.5;  // about +z
inline constexpr double kPlatformSizeM = 0.100;              // square plates
inline constexpr double kPlatformThicknessM = 0.010;
inline constexpr double kDropHeightM = 0.070;  // blocks are spawned at this z
inline constexpr double kMatchDurationS = 60.0;
inline constexpr int kNumStaticBlocks = 8;
inline constexpr int kNumDynamicBlocks = 5;

}  // namespace course

// Pose of the team's robot base in the world: red at (-0.2, -0.2, 0) with yaw
// 0, blue at (0.2, 0.2, 0) with yaw pi. The seed report's matrices are the
// inverses, X_BaseW.
Eigen::Isometry3d X_WBase(Team team);

// A square plate; its top face is at top_center_W.z().
struct Platform {
  PlatformKind kind;
  Team team;
  Eigen::Vector3d top_center_W;
};

// The six plates: static A, static B and goal of each team.
const std::array<Platform, 6>& CoursePlatforms();
const Platform& FindPlatform(PlatformKind kind, Team team);

// What a block's name says about it. The course names blocks cube_static1..8
// (odd numbers are blue's, even red's) and cube_dynamic1..5 (nobody's).
struct BlockIdentity {
  BlockKind kind;
  int number;                 // 1-based, as in the name
  std::optional<Team> owner;  // set for static blocks only
};

// The identity of a course block name, or nullopt for any other string.
std::optional<BlockIdentity> ParseBlockName(const std::string& name);
std::string BlockName(BlockKind kind, int number);
// The 13 names, dynamic first.
std::vector<std::string> CourseBlockNames();

// A block and its pose in the world; its white face is the local +z face.
struct BlockState {
  std::string name;
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
};

// One measured block pose, stamped with the time it was captured (s), which
// is earlier than when it was delivered by the sensing latency. What the
// simulator's sensing produces and the estimators consume.
struct BlockSample {
  std::string name;
  double capture_time_s = 0.0;
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
};

}  // namespace lynxstack
