#include "lynxstack/control/block_memory.h"

#include <cmath>

#include "lynxstack/core/forward_kinematics.h"

namespace lynxstack::control {

const char* ToString(BlockPlace place) {
  switch (place) {
    case BlockPlace::kOwnStaticA:
      return "own_static_a";
    case BlockPlace::kOwnStaticB:
      return "own_static_b";
    case BlockPlace::kTurntable:
      return "turntable";
    case BlockPlace::kOwnGoal:
      return "own_goal";
    case BlockPlace::kHeld:
      return "held";
    case BlockPlace::kElsewhere:
      return "elsewhere";
    case BlockPlace::kGone:
      return "gone";
  }
  return "unknown";
}

BlockMemory::BlockMemory(Team team, const BlockMemoryOptions& options)
    : team_(team), options_(options), X_BW_(X_WBase(team).inverse()) {}

const RememberedBlock* BlockMemory::Find(const std::string& name) const {
  for (const RememberedBlock& b : blocks_) {
    if (b.name == name) return &b;
  }
  return nullptr;
}

void BlockMemory::Update(const sim::Observation& o, const LynxModel& model,
                         const ArmHistory& history, bool gripper_closed) {
  for (const BlockSample& s : o.blocks) {
    RememberedBlock* b = nullptr;
    for (RememberedBlock& r : blocks_) {
      if (r.name == s.name) b = &r;
    }
    if (b == nullptr) {
      const std::optional<BlockIdentity> id = ParseBlockName(s.name);
      if (!id || !s.X_WB.matrix().allFinite() || !std::isfinite(s.capture_time_s)) continue;
      blocks_.push_back({});
      b = &blocks_.back();
      b->name = s.name;
      b->kind = id->kind;
      b->owner = id->owner;
    }
    if (!s.X_WB.matrix().allFinite() || !std::isfinite(s.capture_time_s)) continue;
    if (s.capture_time_s < b->latest.capture_time_s) continue;  // late and stale
    b->latest = s;
    b->X_BC = X_BW_ * s.X_WB;
    b->X_EC = EndEffectorPose(model, history.At(s.capture_time_s)).inverse() * b->X_BC;
    // Running means; a block on the turning table moves between samples.
    const auto average = [&](const Eigen::Vector3d& p, bool still, double tolerance, int max_n,
                             Eigen::Vector3d* mean, int* n) {
      if (!still || *n == 0 || (p - *mean).norm() > tolerance) *n = 0;
      *n = std::min(*n + 1, max_n);
      *mean += (p - *mean) / double(*n);
      if (*n == 1) *mean = p;
    };
    const bool resting = b->place == BlockPlace::kOwnStaticA ||
                         b->place == BlockPlace::kOwnStaticB || b->place == BlockPlace::kOwnGoal;
    average(b->X_BC.translation(), resting, options_.still_tolerance_m,
            options_.max_samples_in_mean, &b->p_B_mean, &b->samples_in_mean_B);
    average(b->X_EC.translation(), b->place == BlockPlace::kHeld, options_.held_still_tolerance_m,
            options_.max_samples_in_held_mean, &b->p_E_mean, &b->samples_in_mean_E);
  }
  for (RememberedBlock& b : blocks_) b.place = Classify(b, o.t_s, gripper_closed);
}

BlockPlace BlockMemory::Classify(const RememberedBlock& b, double t_s, bool gripper_closed) const {
  const Eigen::Vector3d p_W = b.latest.X_WB.translation();
  if (p_W.z() < -0.1 || t_s - b.latest.capture_time_s > options_.gone_after_s) {
    return BlockPlace::kGone;
  }
  const double half = 0.5 * course::kBlockEdgeM;
  if (gripper_closed && b.X_EC.translation().norm() < options_.held_distance_m) {
    return BlockPlace::kHeld;
  }
  // Resting on a surface: the centre half an edge above it, give or take a
  // tilted block.
  const auto resting_on = [&](double top_z) {
    return p_W.z() > top_z + 0.5 * half && p_W.z() < top_z + 2.0 * half;
  };
  if (p_W.head<2>().norm() < course::kTurntableRadiusM + options_.platform_margin_m &&
      resting_on(course::kTurntableTopZM)) {
    return BlockPlace::kTurntable;
  }
  const double reach = 0.5 * course::kPlatformSizeM + options_.platform_margin_m;
  for (const Platform& p : CoursePlatforms()) {
    if (p.team != team_) continue;
    const Eigen::Vector2d d = p_W.head<2>() - p.top_center_W.head<2>();
    if (std::abs(d.x()) > reach || std::abs(d.y()) > reach) continue;
    if (p.kind == PlatformKind::kGoal) {
      // The referee's box: strictly inside the plate's footprint, above 40 mm.
      if (std::abs(d.x()) < 0.5 * course::kPlatformSizeM &&
          std::abs(d.y()) < 0.5 * course::kPlatformSizeM && p_W.z() > p.top_center_W.z()) {
        return BlockPlace::kOwnGoal;
      }
      continue;
    }
    if (resting_on(p.top_center_W.z())) {
      return p.kind == PlatformKind::kStaticA ? BlockPlace::kOwnStaticA : BlockPlace::kOwnStaticB;
    }
  }
  return BlockPlace::kElsewhere;
}

bool SeenHeldAbove(const RememberedBlock& b, double since_s, double min_z_m, HeldBlock* held) {
  if (b.latest.capture_time_s < since_s || b.place != BlockPlace::kHeld ||
      b.X_BC.translation().z() <= min_z_m) {
    return false;
  }
  if (held != nullptr) {
    held->X_EC = b.X_EC;
    held->X_EC.translation() = b.p_E_mean;
  }
  return true;
}

}  // namespace lynxstack::control
