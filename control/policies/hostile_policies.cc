#include "lynxstack/control/policies/hostile_policies.h"

#include <algorithm>
#include <cmath>

#include "lynxstack/core/forward_kinematics.h"
#include "lynxstack/core/inverse_kinematics.h"

namespace lynxstack::control {
namespace {

// The end effector's height sweeping: the fingers reach finger_length / 2
// below it, so at the top of the blocks (20 mm) plus 5 mm their tips pass
// 5 mm over the table and hit the blocks' upper three quarters.
constexpr double kSweepZM = course::kTurntableTopZM + course::kBlockEdgeM + 0.005;
constexpr double kLegS = 2.0;

}  // namespace

HostilePolicy::HostilePolicy(Team team) : team_(team), model_(LynxModel::Al5d()) {}

JointCommand HostilePolicy::Step(const Observation& o) {
  const Eigen::Vector3d target_B = X_WBase(team_).inverse() * Target_W(o);
  // Gripper pointing down (z_E along -z), in the vertical plane through the
  // base axis and the target: the pose the five joints can reach. A target
  // out of reach is approached as far as the arm reaches towards it (along
  // the line from the shoulder's height over the base).
  IkResult ik;
  for (double s = 1.0; s >= 0.45 && ik.solutions.empty(); s -= 0.05) {
    Eigen::Vector3d p_B = target_B;
    p_B.head<2>() *= s;
    const double heading = std::atan2(p_B.y(), p_B.x());
    Eigen::Matrix3d R;
    R.col(2) = -Eigen::Vector3d::UnitZ();
    R.col(0) = Eigen::Vector3d(std::cos(heading), std::sin(heading), 0.0);
    R.col(1) = R.col(2).cross(R.col(0));
    IkOptions options;
    options.q_reference = q_ref_;
    Eigen::Isometry3d X_BE = Eigen::Isometry3d::Identity();
    X_BE.linear() = R;
    X_BE.translation() = p_B;
    ik = SolveIk(model_, X_BE, options);
  }
  if (!ik.solutions.empty()) {
    const JointVector step = (ik.solutions.front() - q_ref_)
                                 .cwiseMax(-kMaxJointSpeedRadPerS * kControlPeriodS)
                                 .cwiseMin(kMaxJointSpeedRadPerS * kControlPeriodS);
    q_ref_ += step;
  }
  JointCommand c;
  c.q_ref = q_ref_.cwiseMax(model_.lower_limits()).cwiseMin(model_.upper_limits());
  c.gripper_mm = model_.gripper.command_max_mm;  // open: the widest broom
  return c;
}

Eigen::Vector3d SweeperPolicy::Target_W(const Observation& o) {
  // A chord through the axis, perpendicular to the line between the bases,
  // out to the table's rim and a little beyond: the fingers cross every
  // radius the blocks ride at.
  const Eigen::Vector3d across = Eigen::Vector3d(1, -1, 0).normalized();
  const double reach = course::kTurntableRadiusM + 0.01;
  const Eigen::Vector3d end = reach * across;
  const Eigen::Vector3d target(end.x(), end.y(), kSweepZM);
  // One end, then the other, kLegS each (long enough to get there at the
  // joint speed it moves at).
  const int leg = int(std::floor(o.t_s / kLegS)) % 2;
  return leg == 0 ? target : Eigen::Vector3d(-end.x(), -end.y(), kSweepZM);
}

Eigen::Vector3d RammerPolicy::Target_W(const Observation& o) {
  const Team other = team() == Team::kRed ? Team::kBlue : Team::kRed;
  const Eigen::Vector3d their_W =
      X_WBase(other) * EndEffectorPose(model(), o.opponent.q).translation();
  // Out of reach (on its own side), as far towards it as the arm reaches.
  return their_W;
}

Eigen::Vector3d AboveBlocksPolicy::Target_W(const Observation& o) {
  // The integral of the measured height's error, 5 % of it a tick (a time
  // constant of 0.4 s), within 3 cm.
  const double z = (X_WBase(team()) * EndEffectorPose(model(), o.own.q).translation()).z();
  z_correction_m_ = std::clamp(z_correction_m_ + 0.05 * (kAboveBlocksZM - z), -0.03, 0.03);
  Eigen::Vector3d p = Spot_W(o);
  p.z() += z_correction_m_;
  return p;
}

Eigen::Vector3d ParkerPolicy::Spot_W(const Observation&) {
  return Eigen::Vector3d(0.0, 0.0, kAboveBlocksZM);  // the table's axis
}

Eigen::Vector3d SwingerPolicy::Spot_W(const Observation& o) {
  // The sweeper's chord, out to the blocks' outer edge, as a sine.
  const Eigen::Vector3d across = Eigen::Vector3d(1, -1, 0).normalized();
  const double s = std::sin(2.0 * M_PI * o.t_s / kSwingPeriodS);
  Eigen::Vector3d p = s * (course::kTurntableRadiusM - 0.01) * across;
  p.z() = kAboveBlocksZM;
  return p;
}

Eigen::Vector3d HovererPolicy::Spot_W(const Observation& o) {
  // Spot k: a fixed sequence of points within 80 mm of the axis (a
  // golden-angle spiral, so that consecutive spots are far apart).
  const int k = int(std::floor(o.t_s / kHoverDwellS));
  const double angle = 2.399963229728653 * k;  // the golden angle
  const double r = 0.02 + 0.06 * std::fmod(0.618033988749895 * (k + 1), 1.0);
  return Eigen::Vector3d(r * std::cos(angle), r * std::sin(angle), kAboveBlocksZM);
}

}  // namespace lynxstack::control
