#pragma once

// Internal to lynxstack::ocp: the point-to-point NLP of point_to_point.h.
// Segments: 0 the lift, 1 the transfer, 2 the descent.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "lynxstack/core/lynx_model.h"
#include "lynxstack/ocp/point_to_point.h"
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
  PointToPointNlp(const LynxModel& model, const PointToPointOptions& options,
                  const PointToPointEnds& ends, const SampleGrid& grid);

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

  LynxModel model_;
  PointToPointOptions options_;
  PointToPointEnds ends_;
  SampleGrid grid_;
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

// The starting point: q_l, q_h by inverse kinematics of the lift and hover
// poses (nearest q0 and q_g), at rest, T from the joint distance at 70 % of
// the velocity and acceleration limits. False if either pose has no exact
// solution.
bool PointToPointStartGuess(const LynxModel& model, const PointToPointOptions& options,
                            const PointToPointEnds& ends, Eigen::VectorXd* x0);

}  // namespace lynxstack::ocp::internal
