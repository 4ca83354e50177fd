#pragma once

// The course's block randomiser (docs/COURSE.md, "The world"), seeded: the same
// seed gives the same layout, bit for bit (RandomStream). It draws from the
// course's distribution in the course's order; it does not reproduce the
// course's numpy stream.
//
//  - Dynamic blocks: nominal (+/-0.06, 0), (0, +/-0.06), (0, 0), each moved by
//    U(-0.018, 0.018) in x and in y.
//  - Static blocks: platform A's four slots (-0.125 | -0.075, 0.275 | 0.225)
//    and platform B's (-0.025 | 0.025, 0.400 | 0.350), in blue's world
//    coordinates, are shuffled and the first two of each taken, each moved by
//    U(-0.013, 0.013) in x and y: blue's cube_static1, 3 on A and 5, 7 on B.
//    Red's cube_static(2k) is blue's cube_static(2k-1) turned by pi about the
//    world z axis: (-x, -y, z), yaw + pi.
//  - Orientation R = Rz(yaw) Ry(pitch) Rx(roll), roll and pitch each a
//    uniformly random multiple of pi/2, yaw U[0, pi). Centres at z = 0.07.

#include <cstdint>
#include <optional>
#include <vector>

#include "lynxstack/core/course_world.h"

namespace lynxstack {

// The 13 blocks at their spawn poses, dynamic first (as CourseBlockNames()).
std::vector<BlockState> RandomizeBlocks(std::uint64_t seed);

// The top height (m) of the surface under the point (x, y): the turntable or
// a platform; nullopt over the floor (a block there falls out of play).
std::optional<double> SupportTopZ(const Eigen::Vector2d& p_W);

// Where a block spawned with a face down comes to rest if dropped straight
// onto the support under its centre: same x, y and orientation, centre half
// an edge above the support. This is the ideal outcome of the drop, not a
// simulation of it (the Bullet world settles blocks physically); nullopt if
// there is no support under it.
std::optional<Eigen::Isometry3d> IdealRestingPose(const Eigen::Isometry3d& X_W_spawn);

// IdealRestingPose of every block; blocks with no support keep their pose.
std::vector<BlockState> IdealRestingLayout(const std::vector<BlockState>& spawned);

}  // namespace lynxstack
