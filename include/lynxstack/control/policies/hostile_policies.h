#pragma once

// Hostile opponents: none scores; each makes the other arm's match harder,
// as teams of the 2020 course did. Two for the fault-injection trials
// (docs/HARDENING.md):
//
//   SweeperPolicy  sweeps the turntable: its gripper, open, at block height,
//                  crosses the table along a chord through the axis and back,
//                  again and again, knocking off or scattering what rides it.
//   RammerPolicy   keeps colliding: it drives its gripper at the other arm's
//                  gripper (computed from the other arm's measured joints),
//                  or as far towards it as it reaches.
//
// and three that stay above the blocks, never reaching down (their open
// finger tips 20 mm above the blocks' tops, touching none), in the other
// arm's way only (the forecast's cases, docs/RESULTS.md):
//
//   ParkerPolicy   parks its gripper over the table's centre and stays;
//   SwingerPolicy  swings it slowly along the sweeper's chord, a sine of
//                  period kSwingPeriodS;
//   HovererPolicy  moves it to a new spot over the table every kHoverDwellS,
//                  spots drawn from a fixed sequence (the same each match).
//
// Both move their set-point towards an inverse-kinematics target at most
// kMaxJointSpeedRadPerS per joint, as a careful controller would, so that
// their hostility is in where they go, not in commands the guard refuses.

#include "lynxstack/control/policies/policy.h"
#include "lynxstack/core/lynx_model.h"

namespace lynxstack::control {

class HostilePolicy : public Policy {
 public:
  static constexpr double kMaxJointSpeedRadPerS = 1.5;

  explicit HostilePolicy(Team team);
  JointCommand Step(const Observation& o) final;
  const PolicyStatistics& statistics() const final { return stats_; }

 protected:
  // Where the gripper should go now (world frame), gripper pointing down.
  virtual Eigen::Vector3d Target_W(const Observation& o) = 0;
  const LynxModel& model() const { return model_; }
  Team team() const { return team_; }

 private:
  Team team_;
  LynxModel model_;
  JointVector q_ref_ = JointVector::Zero();
  PolicyStatistics stats_;
};

class SweeperPolicy final : public HostilePolicy {
 public:
  explicit SweeperPolicy(Team team) : HostilePolicy(team) {}
  PolicyKind kind() const override { return PolicyKind::kSweeper; }

 protected:
  Eigen::Vector3d Target_W(const Observation& o) override;
};

class RammerPolicy final : public HostilePolicy {
 public:
  explicit RammerPolicy(Team team) : HostilePolicy(team) {}
  PolicyKind kind() const override { return PolicyKind::kRammer; }

 protected:
  Eigen::Vector3d Target_W(const Observation& o) override;
};

// Above the blocks: the gripper centre's height for finger tips (5 mm past
// it) 20 mm above the blocks' tops on the table. The arm sags under its
// set-points (the course's PID has no gravity term: 11 mm here), so these
// policies hold the measured height there: their target's height is
// corrected by the integral of the measured error.
inline constexpr double kAboveBlocksZM = course::kTurntableTopZM + course::kBlockEdgeM + 0.025;

class AboveBlocksPolicy : public HostilePolicy {
 public:
  explicit AboveBlocksPolicy(Team team) : HostilePolicy(team) {}

 protected:
  Eigen::Vector3d Target_W(const Observation& o) final;
  // Where the gripper should be (world frame, at kAboveBlocksZM).
  virtual Eigen::Vector3d Spot_W(const Observation& o) = 0;

 private:
  double z_correction_m_ = 0.0;
};

class ParkerPolicy final : public AboveBlocksPolicy {
 public:
  explicit ParkerPolicy(Team team) : AboveBlocksPolicy(team) {}
  PolicyKind kind() const override { return PolicyKind::kParker; }

 protected:
  Eigen::Vector3d Spot_W(const Observation& o) override;
};

class SwingerPolicy final : public AboveBlocksPolicy {
 public:
  static constexpr double kSwingPeriodS = 6.0;
  explicit SwingerPolicy(Team team) : AboveBlocksPolicy(team) {}
  PolicyKind kind() const override { return PolicyKind::kSwinger; }

 protected:
  Eigen::Vector3d Spot_W(const Observation& o) override;
};

class HovererPolicy final : public AboveBlocksPolicy {
 public:
  static constexpr double kHoverDwellS = 2.5;
  explicit HovererPolicy(Team team) : AboveBlocksPolicy(team) {}
  PolicyKind kind() const override { return PolicyKind::kHoverer; }

 protected:
  Eigen::Vector3d Spot_W(const Observation& o) override;
};

}  // namespace lynxstack::control
