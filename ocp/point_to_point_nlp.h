#pragma once

// Internal to lynxstack::ocp: the point-to-point NLP of point_to_point.h.
// Segments: 0 the lift, 1 the transfer, 2 the descent.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "lynxstack/core/lynx_model.h"
#include "lynxstack/ocp/point_to_point_problem.h"
#include "trajectory_nlp.h"

namespace lynxstack::ocp::internal {

// The fixed data of one move: where from, where to, the derived heights
// and durations (point_to_point.h).
struct PointToPointEnds {
  JointVector q0, qd0, q_g;
  double t0_s = 0.0;
  Eigen::Vector3d p_start, p_target;  // gripper positions at q0 and at q_g
  double yaw_start = 0.0, yaw_target = 0.0;
  double z_lift = 0.0, z_hover = 0.0;
  double tau_lift_s = 0.0, tau_descent_s = 0.0;
};

class PointToPointNlp final : public TrajectoryNlp {
 public:
  // other_arm: another arm's forecast occupancy; with one, every sample
  // of the three segments has kClearancePoints rows more (trajectory_nlp.h).
  PointToPointNlp(const LynxModel& model, const PointToPointOptions& options,
                  const PointToPointEnds& ends, const SampleGrid& grid,
                  const ArmOccupancy* other_arm = nullptr);

  int num_constraints() const override { return m_; }
  int num_equalities() const override { return 10; }
  void VariableBounds(Eigen::VectorXd* lower, Eigen::VectorXd* upper) const override;
  void ConstraintBounds(Eigen::VectorXd* lower, Eigen::VectorXd* upper) const override;
  double Objective(const Eigen::VectorXd& x, Eigen::VectorXd* gradient) const override;
  void Constraints(const Eigen::VectorXd& x, Eigen::VectorXd* g, Eigen::MatrixXd* jacobian,
                   const std::vector<bool>* needed_rows = nullptr) const override;
  std::vector<std::pair<int, int>> JacobianStructure() const override;
  SampleGrid Violations(const Eigen::VectorXd& x) const override;
  std::vector<RowKey> RowKeys() const override;

  PointToPointPlan ToPlan(const Eigen::VectorXd& x) const;

 private:
  // Segment 0, 1 or 2's columns in x.
  static SegmentColumns Columns(int segment);
  // The time of segment seg's point s, and its derivative with respect to T.
  double SampleTime(int seg, double s, const Eigen::VectorXd& x, double* dt_dT) const;

  LynxModel model_;
  PointToPointOptions options_;
  PointToPointEnds ends_;
  SampleGrid grid_;
  const ArmOccupancy* other_arm_;
  int rows_per_sample_;       // 15 joint rows, 2 geometric, the clearance rows
  double pad_x_m_;            // the own pads' offset (PadOffsetM), fully open
  double clearance_bound_m_;  // the clearance rows' lower bound (ClearanceBound)
  int m_ = 0;
};

// The ends of a move from (q0, qd0) at t0 to X_BE_target (point_to_point.h):
// the target's configuration, the heights and the vertical durations.
// kSolved with an empty message, or kInvalidInput (not gripper-down) or
// kNoStart (no exact inverse kinematics of the target) with one.
PlanStatus MakePointToPointEnds(const LynxModel& model, const PointToPointOptions& options,
                                const JointVector& q0, const JointVector& qd0, double t0,
                                const Eigen::Isometry3d& X_BE_target, PointToPointEnds* ends,
                                std::string* message);

// The lift and hover configurations: inverse kinematics of the gripper-down
// poses above p_start at z_lift (nearest q0) and above p_target at z_hover
// (nearest q_g). False if either has no exact solution.
bool LiftAndHoverConfigurations(const LynxModel& model, const PointToPointEnds& ends,
                                JointVector* q_l, JointVector* q_h);

// x with the arm at rest at q_l and q_h and the transfer a rest-to-rest
// quintic as short as `fraction` of the joint velocity and acceleration
// limits allows (at least min_transfer_duration_s, at most
// max_transfer_duration_s): per joint, distance d over T peaks at
// 1.875 d / T in velocity and 5.7735 d / T^2 in acceleration.
Eigen::VectorXd RestToRestTransfer(const LynxModel& model, const PointToPointOptions& options,
                                   const JointVector& q_l, const JointVector& q_h, double fraction);

// The fraction of the limits Ipopt's starting transfer moves at.
inline constexpr double kStartGuessFractionOfLimits = 0.7;

// Ipopt's starting point: the rest-to-rest transfer at 70 % of the limits.
// False if the lift or the hover pose has no exact inverse kinematics.
bool PointToPointStartGuess(const LynxModel& model, const PointToPointOptions& options,
                            const PointToPointEnds& ends, Eigen::VectorXd* x0);

// The closed-form plan point_to_point.h tries first: the NLP's optimum
// among plans at rest at both points, if no constraint but the joint
// velocity and acceleration limits binds: the rest-to-rest transfer whose
// duration minimises T + the effort, or the shortest the limits the NLP's
// rows keep allow (tightened by the margin, less 0.1 % so that a peak
// sampled exactly at it is inside), whichever is longer.
Eigen::VectorXd PointToPointClosedForm(const LynxModel& model, const PointToPointOptions& options,
                                       const JointVector& q_l, const JointVector& q_h);

}  // namespace lynxstack::ocp::internal
