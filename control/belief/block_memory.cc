#include "lynxstack/control/belief/block_memory.h"

#include <algorithm>
#include <cmath>

#include "lynxstack/core/forward_kinematics.h"

namespace lynxstack::control {
namespace {

// How far a held block's centre may sit from the gripper's: the fingers
// close on it up to half an edge off centre.
constexpr double kHeldOffsetM = 0.010;

}  // namespace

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
    : team_(team),
      options_(options),
      sigma_m_(options.position_sigma_m),
      X_BW_(X_WBase(team).inverse()) {}

void BlockMemory::set_position_sigma_m(double sigma_m) {
  if (!std::isfinite(sigma_m)) return;
  sigma_m_ = std::max(sigma_m, options_.position_sigma_m);
  noise_ratio_ = sigma_m_ / options_.position_sigma_m;
  confirm_samples_ = int(std::ceil(noise_ratio_ - 1e-9));
}

double BlockMemory::AtLeastSigmas(double nominal_m, double k) const {
  return std::max(nominal_m, k * sigma_m_);
}

double BlockMemory::GrownWithNoise(double nominal_m, double k) const {
  return nominal_m + k * (sigma_m_ - options_.position_sigma_m);
}

std::optional<Eigen::Vector3d> BlockMemory::RestingCentreB(const RememberedBlock& b) const {
  if (noise_ratio_ == 1.0) return b.X_BC.translation();
  if (b.samples_in_mean_B < noise_ratio_ * noise_ratio_) return std::nullopt;
  return b.p_B_mean;
}

const RememberedBlock* BlockMemory::Find(const std::string& name) const {
  for (const RememberedBlock& b : blocks_) {
    if (b.name == name) return &b;
  }
  return nullptr;
}

void BlockMemory::Update(const Observation& o, const LynxModel& model, const ArmHistory& history,
                         bool gripper_closed) {
  // Noisier sensing: the distance at which a sample restarts a mean grows
  // by five deviations of the noise beyond the nominal one (at large noise
  // about 5 sigma, which its 3-D norm exceeds in one sample of 10^5), and the
  // means are longer by the noise ratio squared (the same standard error),
  // up to their caps.
  const double r = noise_ratio_;
  const auto lengthened = [&](int n, int cap) {
    if (r == 1.0) return n;
    return std::clamp(int(std::ceil(n * r * r)), n, std::max(n, cap));
  };
  for (const BlockSample& s : o.blocks) {
    RememberedBlock* b = nullptr;
    bool first_sample = false;
    for (RememberedBlock& known : blocks_) {
      if (known.name == s.name) b = &known;
    }
    if (b == nullptr) {
      const std::optional<BlockIdentity> id = ParseBlockName(s.name);
      if (!id || !s.X_WB.matrix().allFinite() || !std::isfinite(s.capture_time_s)) continue;
      blocks_.push_back({});
      b = &blocks_.back();
      b->name = s.name;
      b->kind = id->kind;
      b->owner = id->owner;
      first_sample = true;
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
    average(b->X_BC.translation(), resting, GrownWithNoise(options_.still_tolerance_m, 5.0),
            lengthened(options_.max_samples_in_mean, options_.max_noisy_samples_in_mean),
            &b->p_B_mean, &b->samples_in_mean_B);
    average(b->X_EC.translation(), b->place == BlockPlace::kHeld,
            GrownWithNoise(options_.held_still_tolerance_m, 5.0),
            lengthened(options_.max_samples_in_held_mean, options_.max_noisy_samples_in_held_mean),
            &b->p_E_mean, &b->samples_in_mean_E);
    // Noisier sensing: a new place needs confirm_samples_ samples in a row
    // that put the block anywhere but its current place (it takes the
    // last one's), so that noise alone does not move it; a block's first
    // sample places it.
    if (confirm_samples_ > 1) {
      const BlockPlace seen = Classify(*b, o.t_s, gripper_closed);
      if (seen == b->place || first_sample || ++b->samples_against_place >= confirm_samples_) {
        b->place = seen;
        b->samples_against_place = 0;
      }
    }
  }
  for (RememberedBlock& b : blocks_) {
    // Without a new sample: a block unseen for too long is gone, and one
    // held is let go when the gripper opens. (At the nominal noise every
    // block is classified again every tick, as the samples above did.)
    const BlockPlace now = Classify(b, o.t_s, gripper_closed);
    if (confirm_samples_ == 1 || now == BlockPlace::kGone ||
        (b.place == BlockPlace::kHeld && !gripper_closed)) {
      b.place = now;
      b.samples_against_place = 0;
    }
  }
}

BlockPlace BlockMemory::Classify(const RememberedBlock& b, double t_s, bool gripper_closed) const {
  const Eigen::Vector3d p_W = b.latest.X_WB.translation();
  if (p_W.z() < -0.1 || t_s - b.latest.capture_time_s > options_.gone_after_s) {
    return BlockPlace::kGone;
  }
  const double half = 0.5 * course::kBlockEdgeM;
  // The margins below are the nominal ones or, if larger, three standard
  // deviations of the noise beyond the surface's (a held block's: an offset
  // in the grip of up to 10 mm and four deviations of the noise's 3-D norm,
  // which exceeds 4 sigma in one sample of 900).
  const double held_m = std::max(options_.held_distance_m, kHeldOffsetM + 4.0 * sigma_m_);
  if (gripper_closed && b.X_EC.translation().norm() < held_m) return BlockPlace::kHeld;
  // Resting on a surface: the centre half an edge above it, give or take a
  // tilted block.
  const double below = AtLeastSigmas(0.5 * half, 3.0);
  const double above = AtLeastSigmas(half, 3.0);
  const auto resting_on = [&](double top_z) {
    return p_W.z() > top_z + (half - below) && p_W.z() < top_z + (half + above);
  };
  const double margin = AtLeastSigmas(options_.platform_margin_m, 3.0);
  if (p_W.head<2>().norm() < course::kTurntableRadiusM + margin &&
      resting_on(course::kTurntableTopZM)) {
    return BlockPlace::kTurntable;
  }
  const double reach = 0.5 * course::kPlatformSizeM + margin;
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
