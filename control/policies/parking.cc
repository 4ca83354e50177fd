#include "lynxstack/control/policies/parking.h"

#include <cmath>
#include <limits>
#include <vector>

#include "lynxstack/control/motion/clearance.h"
#include "lynxstack/control/motion/grasp_geometry.h"
#include "lynxstack/control/skills/pick_skill.h"
#include "lynxstack/control/skills/placement.h"
#include "lynxstack/core/cube_grasps.h"
#include "lynxstack/core/geometry.h"
#include "lynxstack/core/inverse_kinematics.h"

namespace lynxstack::control {

namespace {

constexpr double kFreeRadiusM = 0.035;
constexpr double kStepM = 0.01;
constexpr double kAvoidRadiusM = 0.02;
// The gripper's clearance from the other blocks' footprints (their
// circumscribed circles, up to their tops) through a put-down and its
// retreat: the plate's 2 mm (TryPutDowns), over positions sensed to a
// millimetre. The retreat is sampled every 6 mm or less of its 57 mm,
// under a footprint's 14 mm radius.
constexpr double kSweepMarginM = 0.002;
constexpr int kRetreatSamples = 10;

// The own statics that may have to be taken from the side (no top grasp
// reaches them, as OptimalPolicy judges, or none would 1 cm further out:
// the judgement flips on a few millimetres of sensed position at the edge
// of the wrist's reach): their side picks' sweeps are kept free.
std::vector<Eigen::Vector3d> SidePicksB(const LynxModel& model, const BlockMemory& memory,
                                        const JointVector& q_reference) {
  std::vector<Eigen::Vector3d> side_picks_B;
  CubeGraspOptions top_only;
  top_only.include_side_grasps = false;
  top_only.q_reference = q_reference;
  for (const RememberedBlock& b : memory.blocks()) {
    if (b.kind != BlockKind::kStatic || b.owner != memory.team() ||
        (b.place != BlockPlace::kOwnStaticA && b.place != BlockPlace::kOwnStaticB)) {
      continue;
    }
    Eigen::Isometry3d X_BC = b.X_BC;
    X_BC.translation() =
        b.p_B_mean + 0.01 * Eigen::Vector3d(b.p_B_mean.x(), b.p_B_mean.y(), 0).normalized();
    if (FeasibleCubeGrasps(model, X_BC, top_only).empty()) side_picks_B.push_back(b.p_B_mean);
  }
  return side_picks_B;
}

// Whether a block at p_B may have to be taken from the side: no top grasp
// reaches it 1 cm further out (SidePicksB's judgement, of the block
// upright: its yaw there is not known yet, and the wrist's roll covers it).
bool MayNeedSidePick(const LynxModel& model, const Eigen::Vector3d& p_B,
                     const JointVector& q_reference) {
  CubeGraspOptions top_only;
  top_only.include_side_grasps = false;
  top_only.q_reference = q_reference;
  const Eigen::Isometry3d X_BC = MakePose(
      Eigen::Matrix3d::Identity(), p_B + 0.01 * Eigen::Vector3d(p_B.x(), p_B.y(), 0).normalized());
  return FeasibleCubeGrasps(model, X_BC, top_only).empty();
}

// Whether the spot p is free: no block seen within kFreeRadiusM, none of
// avoid_B within kAvoidRadiusM, out of every side pick's sweep (the open
// fingers would land on a block there and push it in), and, if the block
// set down at p may itself have to be taken from the side, no block in
// that pick's sweep (tuning seed 219: a regrasp's set-down at the edge of
// the reach, taken again from the side, dragged a parked block 55 mm
// behind it along, which fell beside the tower and left no placement).
bool SpotFree(const LynxModel& model, const BlockMemory& memory, const std::string& block,
              const Eigen::Vector3d& p, const std::vector<Eigen::Vector3d>& avoid_B,
              const std::vector<Eigen::Vector3d>& side_picks_B, const JointVector& q_reference) {
  bool free = true, in_own_sweep = false;
  for (const RememberedBlock& b : memory.blocks()) {
    if (b.name == block || b.place == BlockPlace::kGone || b.place == BlockPlace::kHeld) continue;
    if ((b.p_B_mean - p).head<2>().norm() < kFreeRadiusM &&
        std::abs(b.p_B_mean.z() - p.z()) < 0.03) {
      free = false;
    }
    const bool on_platform =
        b.place == BlockPlace::kOwnStaticA || b.place == BlockPlace::kOwnStaticB;
    in_own_sweep = in_own_sweep || (on_platform && InSidePickSweep(model, p, b.p_B_mean));
  }
  for (const Eigen::Vector3d& a : avoid_B) free = free && (a - p).head<2>().norm() >= kAvoidRadiusM;
  for (const Eigen::Vector3d& target : side_picks_B)
    free = free && !InSidePickSweep(model, target, p);
  return free && !(in_own_sweep && MayNeedSidePick(model, p, q_reference));
}

// Whether the gripper at q_put (the put-down's pose, the descent's lowest)
// and along its first retreat (PlaceSkill::Release: up retreat_height_m
// and, with the stacking grip, stacking_back_off_m towards the base, the
// orientation held: the gripper's points translate) keeps out of every
// column of others_B. The stacking grip's palm sits 37 mm towards the
// base from the block's centre at its height, so a block parked there
// (55 mm, tuning seed 330) is swept off its plate by the back-off.
bool PutDownSweepClear(const LynxModel& model, const JointVector& q_put,
                       const Eigen::Vector3d& p_E_put, bool stacking, const PlaceOptions& place,
                       const std::vector<Eigen::Vector3d>& others_B) {
  const Eigen::Vector3d towards_base = -Eigen::Vector3d(p_E_put.x(), p_E_put.y(), 0.0).normalized();
  const Eigen::Vector3d d = place.retreat_height_m * Eigen::Vector3d::UnitZ() +
                            (stacking ? place.stacking_back_off_m : 0.0) * towards_base;
  const std::vector<Eigen::Vector3d> points = GripperPoints(model, q_put);
  for (const Eigen::Vector3d& o : others_B) {
    const Column c = BlockColumn(o, kSweepMarginM);
    for (int k = 0; k <= kRetreatSamples; ++k) {
      const Eigen::Vector3d shift = (double(k) / kRetreatSamples) * d;
      for (const Eigen::Vector3d& q : points) {
        const Eigen::Vector3d x = q + shift;
        if ((x.head<2>() - c.center_B).norm() < c.radius_m && x.z() < c.top_z_m + kSweepMarginM)
          return false;
      }
    }
  }
  return true;
}

// The put-downs at the free spot p on the platform centred at c, each grip
// tried: the best so far kept in *best (its cost in *best_cost). White up
// or down is turned to a side by the stacking grip; on a side it stays
// there gripper down, at any of eight yaws (which set where the white face
// points, so whether the grasp that takes it again reaches).
void TryPutDowns(const LynxModel& model, const Eigen::Isometry3d& X_EC, const Eigen::Vector3d& p,
                 const Eigen::Vector3d& c, PlatformKind kind, const PlaceOptions& place,
                 const JointVector& q_reference, const std::vector<Eigen::Vector3d>& others_B,
                 std::optional<ParkingChoice>* best, double* best_cost) {
  IkOptions ik;
  ik.q_reference = q_reference;
  for (int g = 0; g <= 8; ++g) {
    const bool stacking = g == 8;
    const Eigen::Matrix3d R = stacking ? StackingGripRotation(p) : TopGraspRotation(g * M_PI / 4);
    const Eigen::Isometry3d X_put =
        GripperPoseForBlock(X_EC, p + place.release_gap_m * Eigen::Vector3d::UnitZ(), R, stacking);
    const IkResult at = SolveIk(model, X_put, ik);
    if (!at.exact()) continue;
    Eigen::Isometry3d X_above = X_put;
    X_above.translation().z() += place.approach_height_m;
    if (!SolveIk(model, X_above, ik).exact()) continue;
    // The palm and pads clear of the plate (2 mm).
    bool clear = true;
    for (const Eigen::Vector3d& q : GripperPoints(model, at.solutions.front())) {
      const Eigen::Vector2d d = (q - c).head<2>();
      if (std::abs(d.x()) < 0.5 * course::kPlatformSizeM + 0.002 &&
          std::abs(d.y()) < 0.5 * course::kPlatformSizeM + 0.002 && q.z() < c.z() + 0.002) {
        clear = false;
      }
    }
    if (!clear || !PutDownSweepClear(model, at.solutions.front(), X_put.translation(), stacking,
                                     place, others_B)) {
      continue;
    }
    const Eigen::Matrix3d R_BC = X_put.linear() * X_EC.linear();
    const double white = WhiteFaceHeading(R_BC);
    bool repick = false;
    if (std::isfinite(white)) {
      const Eigen::Isometry3d X_grasp =
          MakePose(TopGraspRotation(TopGraspYawForWhiteOnTop(white)), p);
      Eigen::Isometry3d X_hover = X_grasp, X_lift = X_grasp;
      X_hover.translation().z() += PickOptions{}.hover_height_m;
      X_lift.translation().z() += PickOptions{}.lift_height_m;
      repick = SolveIk(model, X_grasp, ik).exact() && SolveIk(model, X_hover, ik).exact() &&
               SolveIk(model, X_lift, ik).exact();
    }
    const double cost = (repick ? 0.0 : 100.0) + (at.solutions.front() - q_reference).norm();
    if (cost < *best_cost) {
      *best_cost = cost;
      *best = ParkingChoice{p, kind, X_put.linear(), stacking, repick};
    }
  }
}

}  // namespace

std::optional<ParkingChoice> ChooseParking(const LynxModel& model, const Eigen::Isometry3d& X_EC,
                                           const BlockMemory& memory, const std::string& block,
                                           const JointVector& q_reference,
                                           const PlaceOptions& place,
                                           const std::vector<Eigen::Vector3d>& avoid_B,
                                           double inside_edge_m) {
  // The block and inside_edge_m inside the plate's edge.
  const double half = 0.5 * (course::kPlatformSizeM - course::kBlockEdgeM) - inside_edge_m;
  std::optional<ParkingChoice> best;
  double best_cost = std::numeric_limits<double>::infinity();
  const std::vector<Eigen::Vector3d> side_picks_B = SidePicksB(model, memory, q_reference);
  std::vector<Eigen::Vector3d> others_B;
  for (const RememberedBlock& b : memory.blocks()) {
    if (b.name != block && b.place != BlockPlace::kGone && b.place != BlockPlace::kHeld)
      others_B.push_back(b.p_B_mean);
  }
  for (const PlatformKind kind : {PlatformKind::kStaticB, PlatformKind::kStaticA}) {
    const Eigen::Vector3d c = memory.X_BW() * FindPlatform(kind, memory.team()).top_center_W;
    for (double dx = -half; dx <= half + 1e-9; dx += kStepM) {
      for (double dy = -half; dy <= half + 1e-9; dy += kStepM) {
        const Eigen::Vector3d p = c + Eigen::Vector3d(dx, dy, 0.5 * course::kBlockEdgeM);
        if (!SpotFree(model, memory, block, p, avoid_B, side_picks_B, q_reference)) continue;
        TryPutDowns(model, X_EC, p, c, kind, place, q_reference, others_B, &best, &best_cost);
      }
    }
  }
  return best;
}

}  // namespace lynxstack::control
