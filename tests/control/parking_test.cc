// Where a turntable block is set down to be taken again (parking.h), and
// the side pick's sweep it must keep out of (pick_skill.h).

#include "lynxstack/control/policies/parking.h"

#include <gtest/gtest.h>

#include <cmath>

#include "lynxstack/control/belief/arm_history.h"
#include "lynxstack/control/belief/block_memory.h"
#include "lynxstack/control/motion/clearance.h"
#include "lynxstack/control/skills/pick_skill.h"
#include "lynxstack/control/skills/placement.h"
#include "lynxstack/core/block_randomizer.h"
#include "lynxstack/core/course_world.h"
#include "lynxstack/core/cube_grasps.h"
#include "lynxstack/core/geometry.h"
#include "lynxstack/core/inverse_kinematics.h"

namespace lynxstack::control {
namespace {

// Along u (the base axis to the target) and across it, base frame.
Eigen::Vector3d Offset(const Eigen::Vector3d& target, double along_m, double across_m) {
  const Eigen::Vector3d u = Eigen::Vector3d(target.x(), target.y(), 0).normalized();
  const Eigen::Vector3d v(-u.y(), u.x(), 0);
  return target + along_m * u + across_m * v;
}

// Reference cases: the bounds are the stand-off (50 mm) plus half a finger
// (20 mm) plus a block's half-diagonal (14.1 mm) short of the target, and
// the open fingers' outer faces (28 mm) plus 14.1 mm across.
TEST(InSidePickSweep, ReferenceCases) {
  const LynxModel model = LynxModel::Al5d();
  const Eigen::Vector3d target(0.32, 0.07, 0.04);
  // Blue's seed-2 parking before the rule: 41 mm short, 15.5 mm across.
  EXPECT_TRUE(InSidePickSweep(model, target, Offset(target, -0.041, 0.0155)));
  EXPECT_TRUE(InSidePickSweep(model, target, Offset(target, -0.083, -0.041)));
  EXPECT_FALSE(InSidePickSweep(model, target, Offset(target, -0.086, 0.0)));
  EXPECT_FALSE(InSidePickSweep(model, target, Offset(target, -0.04, 0.043)));
  EXPECT_FALSE(InSidePickSweep(model, target, Offset(target, -0.04, -0.043)));
  // Beyond the target: the side pick never goes there.
  EXPECT_FALSE(InSidePickSweep(model, target, Offset(target, 0.02, 0.0)));
  // Heights do not matter: judged horizontally.
  EXPECT_TRUE(
      InSidePickSweep(model, target, Offset(target, -0.03, 0.0) + Eigen::Vector3d(0, 0, 0.1)));
}

// A memory that has seen these blocks (world-frame poses) for five ticks:
// a match's sensed means, as its inputs to ChooseParking.
BlockMemory MemoryOfPoses(const LynxModel& model, Team team,
                          const std::vector<std::pair<std::string, Eigen::Isometry3d>>& seen_W) {
  BlockMemory memory(team);
  ArmHistory history;
  for (int k = 0; k < 5; ++k) {
    Observation o;
    o.t_s = 0.02 * k;
    o.team = team;
    for (const auto& [name, X_W] : seen_W) o.blocks.push_back({name, o.t_s, X_W});
    history.Add(o.t_s, o.own.q);
    memory.Update(o, model, history, false);
  }
  return memory;
}

// The same for blocks seen upright at these positions.
BlockMemory MemoryOf(const LynxModel& model, Team team,
                     const std::vector<std::pair<std::string, Eigen::Vector3d>>& seen_W) {
  std::vector<std::pair<std::string, Eigen::Isometry3d>> poses;
  for (const auto& [name, p_W] : seen_W) {
    poses.emplace_back(name, MakePose(Eigen::Matrix3d::Identity(), p_W));
  }
  return MemoryOfPoses(model, team, poses);
}

// Over 300 of the course's layouts, both teams: the spot chosen for a held
// turntable block is 35 mm from every block seen on the platforms and out
// of the side-pick sweep of every own static no top grasp reaches (the far
// slots of platform A: 156 statics in the 300 cases), and a spot is
// found in nearly every layout (the platforms hold two statics each, with
// room to spare).
TEST(ChooseParking, KeepsOutOfTheStaticsSidePickSweepsOver300Layouts) {
  const LynxModel model = LynxModel::Al5d();
  int chosen = 0, cases = 0, side_picks = 0;
  CubeGraspOptions top_only;
  top_only.include_side_grasps = false;
  for (std::uint64_t seed = 1; seed <= 150; ++seed) {
    const std::vector<BlockState> spawn = RandomizeBlocks(seed);
    for (const Team team : {Team::kRed, Team::kBlue}) {
      ++cases;
      std::vector<std::pair<std::string, Eigen::Isometry3d>> seen_W;
      for (const BlockState& b : spawn) {
        if (b.name.find("dynamic") != std::string::npos) continue;  // on the table
        const std::optional<Eigen::Isometry3d> rest = IdealRestingPose(b.X_WB);
        ASSERT_TRUE(rest.has_value()) << b.name;
        seen_W.emplace_back(b.name, *rest);
      }
      const BlockMemory memory = MemoryOfPoses(model, team, seen_W);
      const std::optional<ParkingChoice> spot =
          ChooseParking(model, Eigen::Isometry3d::Identity(), memory, "cube_dynamic1",
                        JointVector::Zero(), PlaceOptions{});
      if (!spot) continue;
      ++chosen;
      for (const RememberedBlock& b : memory.blocks()) {
        if (b.place != BlockPlace::kOwnStaticA && b.place != BlockPlace::kOwnStaticB) continue;
        EXPECT_GE((b.p_B_mean - spot->p_B).head<2>().norm(), 0.035) << seed << " " << b.name;
        Eigen::Isometry3d X_BC = b.X_BC;
        X_BC.translation() = b.p_B_mean;
        if (b.kind != BlockKind::kStatic || !FeasibleCubeGrasps(model, X_BC, top_only).empty())
          continue;
        ++side_picks;
        EXPECT_FALSE(InSidePickSweep(model, b.p_B_mean, spot->p_B)) << seed << " " << b.name;
      }
    }
  }
  EXPECT_GE(chosen, cases * 95 / 100);
  EXPECT_GE(side_picks, cases / 5);
}

// A spot where a set-down failed is not chosen again: the next choice is
// 20 mm or more from it, and from a second one after that.
TEST(ChooseParking, AvoidsSpotsWhereASetDownFailed) {
  const LynxModel model = LynxModel::Al5d();
  BlockMemory memory(Team::kRed);
  ArmHistory history;
  history.Add(0.0, JointVector::Zero());
  const Eigen::Isometry3d X_EC = Eigen::Isometry3d::Identity();
  std::vector<Eigen::Vector3d> failed;
  for (int k = 0; k < 3; ++k) {
    const std::optional<ParkingChoice> spot = ChooseParking(
        model, X_EC, memory, "cube_dynamic1", JointVector::Zero(), PlaceOptions{}, failed);
    ASSERT_TRUE(spot.has_value()) << k;
    for (const Eigen::Vector3d& f : failed) EXPECT_GE((spot->p_B - f).head<2>().norm(), 0.02) << k;
    failed.push_back(spot->p_B);
  }
}

// A held block's pose in the gripper from a match's printout: the
// rotation made orthonormal again.
Eigen::Isometry3d Grip(const Eigen::Matrix3d& R_EC_printed, const Eigen::Vector3d& p_EC) {
  return MakePose(Eigen::Quaterniond(R_EC_printed).normalized().toRotationMatrix(), p_EC);
}

// Tuning seed 330 (camera, red, against `seed`), 17.92 s: static6 held
// white face down, to be set down 15 mm inside an own plate with its white
// face to a side; a set-down 10 mm from cube_dynamic2 has failed. The
// inputs are the match's (its sensed means, grip, arm and the failed spot).
// With the stacking grip the palm sits 37 mm towards the base from the
// block's centre at its height, and the retreat backs off 4 cm more: the
// match's choice, (0.115, -0.275) on static A, swept cube_dynamic2 (55 mm
// towards the base) off the plate, and the match was lost 55 to 86. Now
// the gripper's points, at the put-down and along the first retreat
// (PlaceSkill::Release's: up 4 cm, back 4 cm with the stacking grip, the
// orientation held), stay out of every other block's footprint (its
// circumscribed circle, up to its top), and a white-side spot is still
// found.
TEST(ChooseParking, KeepsTheSetDownsRetreatOffTheBlocksParkedBehindIt) {
  const LynxModel model = LynxModel::Al5d();
  const Team team = Team::kRed;
  const Eigen::Isometry3d X_BW = X_WBase(team).inverse();
  const std::vector<std::pair<std::string, Eigen::Vector3d>> seen_W = {
      {"cube_dynamic2", {0.06451, -0.28331, 0.01008}},
      {"cube_dynamic4", {-0.01463, -0.36058, 0.03035}},
      {"cube_static4", {0.13976, -0.22236, 0.00992}},
      {"cube_static2", {-0.09568, -0.49829, 0.07046}},
      {"cube_static8", {-0.09672, -0.50389, 0.05035}}};
  const BlockMemory memory = MemoryOf(model, team, seen_W);
  Eigen::Matrix3d R_EC;  // as printed, to 5 digits (m12 not printed: 0)
  R_EC << 0.00764, -0.99997, -0.0025, 0.99997, 0.00764, 0.0, 0.00021, -0.0025, 1.0;
  const Eigen::Isometry3d X_EC = Grip(R_EC, {-0.00077, -0.00480, 0.00151});
  JointVector q_reference;
  q_reference << -0.60876, 0.70727, -0.50194, 1.36547, -1.71212;
  const PlaceOptions place;
  const std::optional<ParkingChoice> spot =
      ChooseParking(model, X_EC, memory, "cube_static6", q_reference, place,
                    {X_BW * Eigen::Vector3d(0.065, -0.265, 0.01)}, 0.015);
  ASSERT_TRUE(spot.has_value());
  EXPECT_TRUE(spot->white_side);
  // The put-down as PlaceSkill makes it, and its first retreat.
  const Eigen::Isometry3d X_put =
      GripperPoseForBlock(X_EC, spot->p_B + place.release_gap_m * Eigen::Vector3d::UnitZ(),
                          spot->R_BE, spot->stacking_grip);
  IkOptions ik;
  ik.q_reference = q_reference;
  const IkResult at = SolveIk(model, X_put, ik);
  ASSERT_TRUE(at.exact());
  const Eigen::Vector3d towards_base =
      -Eigen::Vector3d(X_put.translation().x(), X_put.translation().y(), 0).normalized();
  const Eigen::Vector3d retreat =
      place.retreat_height_m * Eigen::Vector3d::UnitZ() +
      (spot->stacking_grip ? place.stacking_back_off_m : 0.0) * towards_base;
  const double half_diagonal = std::sqrt(0.5) * course::kBlockEdgeM;
  for (const auto& [name, p_W] : seen_W) {
    const Eigen::Vector3d c = X_BW * p_W;
    int first_swept = -1;
    for (int k = 20; k >= 0; --k) {
      for (const Eigen::Vector3d& g : GripperPoints(model, at.solutions.front())) {
        const Eigen::Vector3d x = g + (k / 20.0) * retreat;
        if ((x - c).head<2>().norm() < half_diagonal && x.z() < c.z() + 0.5 * course::kBlockEdgeM)
          first_swept = k;
      }
    }
    EXPECT_EQ(first_swept, -1) << name << " swept from " << first_swept
                               << "/20 of the retreat; spot "
                               << (X_WBase(team) * spot->p_B).transpose()
                               << (spot->stacking_grip ? ", stacking grip" : ", top grasp");
  }
}

// Tuning seed 219 (camera, red, against `seed`), 25.5 s: static2 held, to
// be set down with its white face to a side (15 mm inside an own plate);
// cube_dynamic3 is parked on static A. The inputs are the match's. The
// spot chosen with the retreat's check alone (the test above), (0.125,
// -0.235) on static A, is at the edge of a top grasp's reach: static2,
// settled a few millimetres off, was taken again from the side, and that
// pick dragged cube_dynamic3, 55 mm behind it, along; it fell beside the
// tower, no placement was left, and red stood still for the last 29 s
// (lost 28 to 58). Now a spot whose block may need a side pick (no top
// grasp 1 cm further out) keeps that pick's sweep free of the platforms'
// blocks.
TEST(ChooseParking, KeepsTheSidePickOfASpotAtTheEdgeOfTheReachFree) {
  const LynxModel model = LynxModel::Al5d();
  const Team team = Team::kRed;
  const Eigen::Isometry3d X_BW = X_WBase(team).inverse();
  const std::vector<std::pair<std::string, Eigen::Vector3d>> seen_W = {
      {"cube_dynamic1", {0.02581, -0.34969, 0.02982}},
      {"cube_dynamic2", {-0.02287, -0.40380, 0.02962}},
      {"cube_dynamic3", {0.07483, -0.21210, 0.01017}},
      {"cube_static4", {-0.10056, -0.49934, 0.08959}},
      {"cube_static6", {-0.10002, -0.49628, 0.07002}},
      {"cube_static8", {-0.10181, -0.50003, 0.04989}}};
  const BlockMemory memory = MemoryOf(model, team, seen_W);
  Eigen::Matrix3d R_EC;
  R_EC << 0.00143, -0.99986, 0.01671, 0.00054, -0.01671, -0.99986, 1.0, 0.00144, 0.00051;
  const Eigen::Isometry3d X_EC = Grip(R_EC, {0.00007, 0.00025, -0.00064});
  JointVector q_reference;
  q_reference << -0.11055, 1.11913, -1.05545, 1.50712, -0.63937;
  const std::optional<ParkingChoice> spot =
      ChooseParking(model, X_EC, memory, "cube_static2", q_reference, PlaceOptions{}, {}, 0.015);
  ASSERT_TRUE(spot.has_value());
  EXPECT_TRUE(spot->white_side);
  CubeGraspOptions top_only;
  top_only.include_side_grasps = false;
  top_only.q_reference = q_reference;
  const Eigen::Vector3d out = Eigen::Vector3d(spot->p_B.x(), spot->p_B.y(), 0).normalized();
  const bool top_reaches =
      !FeasibleCubeGrasps(model, MakePose(Eigen::Matrix3d::Identity(), spot->p_B + 0.01 * out),
                          top_only)
           .empty();
  for (const auto& [name, p_W] : seen_W) {
    if (name.find("dynamic") == std::string::npos) continue;  // the tower's: not on a platform
    EXPECT_TRUE(top_reaches || !InSidePickSweep(model, spot->p_B, X_BW * p_W))
        << name << " in the side pick's sweep of the spot "
        << (X_WBase(team) * spot->p_B).transpose();
  }
}

}  // namespace
}  // namespace lynxstack::control
