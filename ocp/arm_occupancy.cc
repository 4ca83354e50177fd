#include "lynxstack/ocp/arm_occupancy.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "lynxstack/core/forward_kinematics.h"

namespace lynxstack::ocp {

ArmOccupancy::ArmOccupancy(double t0_s, double dt_s, std::vector<std::vector<Capsule>> steps)
    : t0_s_(t0_s), dt_s_(dt_s), steps_(std::move(steps)) {}

bool ArmOccupancy::IsValid(std::string* why) const {
  const auto fail = [why](const std::string& s) {
    if (why) *why = s;
    return false;
  };
  if (!std::isfinite(t0_s_) || !std::isfinite(dt_s_) || dt_s_ <= 0.0)
    return fail("the occupancy's t0 and dt must be finite, dt > 0");
  for (std::size_t k = 0; k < steps_.size(); ++k) {
    if (steps_[k].size() != steps_.front().size())
      return fail("occupancy step " + std::to_string(k) + " has another number of capsules");
    for (const Capsule& c : steps_[k]) {
      if (!c.a.allFinite() || !c.b.allFinite() || !std::isfinite(c.radius_m) || c.radius_m < 0)
        return fail("occupancy step " + std::to_string(k) + " has a capsule not finite");
    }
  }
  return true;
}

Capsule ArmOccupancy::At(int j, double t_s, Capsule* rate) const {
  const std::size_t jj = std::size_t(j);
  if (rate) *rate = Capsule{};
  const double u = (t_s - t0_s_) / dt_s_;
  if (u <= 0.0 || steps_.size() == 1) return steps_.front()[jj];
  const int last = step_count() - 1;
  if (u >= last) return steps_.back()[jj];
  const int k = std::min(int(std::floor(u)), last - 1);
  const double w = u - k;
  const Capsule& c0 = steps_[std::size_t(k)][jj];
  const Capsule& c1 = steps_[std::size_t(k + 1)][jj];
  if (rate) {
    rate->a = (c1.a - c0.a) / dt_s_;
    rate->b = (c1.b - c0.b) / dt_s_;
    rate->radius_m = (c1.radius_m - c0.radius_m) / dt_s_;
  }
  return {(1 - w) * c0.a + w * c1.a, (1 - w) * c0.b + w * c1.b,
          (1 - w) * c0.radius_m + w * c1.radius_m};
}

double CapsuleDistance(const Capsule& c, const Capsule& rate, const Eigen::Vector3d& p,
                       Eigen::Vector3d* d_dp, double* d_dt) {
  // The nearest point of the axis, c(u) = a + u (b - a), u clamped to [0, 1].
  const Eigen::Vector3d ab = c.b - c.a;
  const double L2 = ab.squaredNorm();
  const double u = L2 > 1e-18 ? std::clamp((p - c.a).dot(ab) / L2, 0.0, 1.0) : 0.0;
  const Eigen::Vector3d e = p - (c.a + u * ab);
  const double n = std::max(e.norm(), 1e-12);
  const Eigen::Vector3d unit = e / n;
  // Envelope: d|e|/d(anything) at the nearest point is unit . d(p - c(u))
  // with u held (an interior u's change moves c along the axis, orthogonal
  // to e; a clamped u does not change).
  if (d_dp) *d_dp = unit;
  if (d_dt) *d_dt = -unit.dot((1 - u) * rate.a + u * rate.b) - rate.radius_m;
  return n - c.radius_m;
}

void ArmOccupancy::AllAt(double t_s, std::vector<Capsule>* capsules,
                         std::vector<Capsule>* rates) const {
  const std::size_t n = std::size_t(capsule_count());
  capsules->resize(n);
  rates->resize(n);
  for (std::size_t j = 0; j < n; ++j) (*capsules)[j] = At(int(j), t_s, &(*rates)[j]);
}

double SoftClearance(const std::vector<Capsule>& capsules, const std::vector<Capsule>& rates,
                     const Eigen::Vector3d& p, Eigen::Vector3d* d_dp, double* d_dt,
                     double beta_per_m) {
  if (d_dp) d_dp->setZero();
  if (d_dt) *d_dt = 0.0;
  if (capsules.empty()) return std::numeric_limits<double>::infinity();
  // d_j and their derivatives; then the log-sum-exp about the least d.
  // (Buffers kept per thread: this runs for every point of every sample.)
  const std::size_t n = capsules.size();
  thread_local std::vector<double> d, dt, e;
  thread_local std::vector<Eigen::Vector3d> dp;
  d.resize(n);
  dt.resize(n);
  e.resize(n);
  dp.resize(n);
  double d_min = std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < n; ++j) {
    d[j] = CapsuleDistance(capsules[j], rates[j], p, &dp[j], &dt[j]);
    d_min = std::min(d_min, d[j]);
  }
  double sum = 0.0;
  for (std::size_t j = 0; j < n; ++j) {
    e[j] = std::exp(-beta_per_m * (d[j] - d_min));
    sum += e[j];
  }
  for (std::size_t j = 0; j < n; ++j) {
    const double w = e[j] / sum;
    if (d_dp) *d_dp += w * dp[j];
    if (d_dt) *d_dt += w * dt[j];
  }
  return d_min - std::log(sum) / beta_per_m;
}

double SoftClearance(const ArmOccupancy& occupancy, const Eigen::Vector3d& p, double t_s,
                     Eigen::Vector3d* d_dp, double* d_dt, double beta_per_m) {
  if (occupancy.empty()) {
    if (d_dp) d_dp->setZero();
    if (d_dt) *d_dt = 0.0;
    return std::numeric_limits<double>::infinity();
  }
  std::vector<Capsule> capsules, rates;
  occupancy.AllAt(t_s, &capsules, &rates);
  return SoftClearance(capsules, rates, p, d_dp, d_dt, beta_per_m);
}

std::array<Capsule, kLinkCapsules> LynxLinkCapsules(const LynxModel& model,
                                                    const Eigen::Isometry3d& X_B_arm,
                                                    const JointVector& q, double g_mm,
                                                    const LinkRadii& radii) {
  const LynxFramePoses f = ForwardKinematicsAllFrames(model, q);
  const Eigen::Isometry3d X_BE = X_B_arm * f.X_BF[kNumArmJoints];
  const Eigen::Vector3d o1 = X_B_arm * f.X_BF[1].translation(),
                        o2 = X_B_arm * f.X_BF[2].translation(),
                        o4 = X_B_arm * f.X_BF[4].translation();
  // In E: the palm at z_E = -37 mm, 60 mm across x_E; the pads at
  // x_E = +/-(half opening + 2.5 mm), from z_E = -35 to +5 mm.
  const auto E = [&X_BE](double x, double z) { return X_BE * Eigen::Vector3d(x, 0.0, z); };
  const double pad_x =
      std::clamp(model.gripper.HalfOpeningM(g_mm), 0.0, model.gripper.open_half_width_m) +
      0.5 * model.gripper.finger_thickness_m;
  return {Capsule{o1, o2, radii.link_m},
          Capsule{o2, o4, radii.link_m},
          Capsule{o4, E(0.0, -0.037), radii.wrist_m},
          Capsule{E(-0.03, -0.037), E(0.03, -0.037), radii.palm_m},
          Capsule{E(pad_x, -0.035), E(pad_x, 0.005), radii.pad_m},
          Capsule{E(-pad_x, -0.035), E(-pad_x, 0.005), radii.pad_m}};
}

}  // namespace lynxstack::ocp
