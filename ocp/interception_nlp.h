#pragma once

// Internal to lynxstack::ocp: the interception NLP of interception.h,
// evaluated with Eigen (no Ipopt types): values, bounds, exact gradient and
// dense constraint Jacobian.

#include <Eigen/Core>
#include <tuple>
#include <vector>

#include "lynxstack/core/lynx_model.h"
#include "lynxstack/ocp/block_motion.h"
#include "lynxstack/ocp/interception_problem.h"
#include "trajectory_nlp.h"

namespace lynxstack::ocp::internal {

// Segments: 0 the approach, 1 the descent.
// Keep-out rows per approach sample: the gripper, the wrist centre, the
// elbow; then, with another arm's occupancy, kClearancePoints rows on every
// sample of both segments.
inline constexpr int kKeepOutPoints = 3;
class InterceptionNlp final : public TrajectoryNlp {
 public:
  InterceptionNlp(const LynxModel& model, const InterceptionOptions& options, const JointVector& q0,
                  const JointVector& qd0, double t0_s, const BlockMotion& block, int face_index,
                  const SampleGrid& grid, const ArmOccupancy* other_arm = nullptr);

  int num_constraints() const override { return m_; }
  int num_equalities() const override { return 20; }
  void VariableBounds(Eigen::VectorXd* lower, Eigen::VectorXd* upper) const override;
  void ConstraintBounds(Eigen::VectorXd* lower, Eigen::VectorXd* upper) const override;
  double Objective(const Eigen::VectorXd& x, Eigen::VectorXd* gradient) const override;
  void Constraints(const Eigen::VectorXd& x, Eigen::VectorXd* g, Eigen::MatrixXd* jacobian,
                   const std::vector<bool>* needed_rows = nullptr) const override;

  InterceptionPlan ToPlan(const Eigen::VectorXd& x) const;

  // The check pass: the points of a uniform grid of
  // options.trajectory.check_samples_per_segment per segment, not already in this
  // NLP's grid, where the trajectory of x breaks a sampled constraint by more
  // than half its margin (joint limits at (1 - margin / 2), the keep-out and
  // the corridor by 1 mm). Empty: x is good between the samples too.
  SampleGrid Violations(const Eigen::VectorXd& x) const override;
  std::vector<RowKey> RowKeys() const override;
  const SampleGrid& grid() const { return grid_; }

  // The Jacobian's structural non-zeros, row by row (each row's columns in
  // increasing order): joint-sample rows touch only their joint's end
  // values (and T), kinematic rows their configuration's variables and T.
  // Entries outside it are zero for every x (a test checks).
  std::vector<std::pair<int, int>> JacobianStructure() const override;

 private:
  using RowBlock = Eigen::Matrix<double, Eigen::Dynamic, kNumVariables>;
  // The ten pose and velocity equalities at configuration q(x), velocity
  // qd(x) and block time t(x).
  void PoseEqualities(const JointVector& q, const Eigen::Matrix<double, 5, kNumVariables>& Q,
                      const JointVector& qd, const Eigen::Matrix<double, 5, kNumVariables>& Qd,
                      double t, double height, double* g, Eigen::Ref<RowBlock> J) const;

  // The keep-out row of a point p (the gripper or the wrist centre) with
  // dp/dx = *dp_dx, and its row of the Jacobian if row is not null.
  double KeepOutRow(const Eigen::Vector3d& p, const Eigen::Matrix<double, 3, kNumVariables>* dp_dx,
                    Eigen::Matrix<double, 1, kNumVariables>* row) const;

  LynxModel model_;
  InterceptionOptions options_;
  JointVector q0_, qd0_;
  double t0_;
  const BlockMotion& block_;
  int face_;
  SampleGrid grid_;
  // Another arm's forecast, and the clearance rows it adds to every sample
  // of both segments (kClearancePoints, or none without one).
  const ArmOccupancy* other_arm_;
  int clearance_rows_ = 0;
  double pad_x_m_;            // the own pads' offset (PadOffsetM)
  double clearance_bound_m_;  // the rows' lower bound (ClearanceBound)
  int m_ = 0;
};

// A starting point: tries approach durations 0.5 to 2.5 s; at each, the top
// grasps of the block's predicted poses at t_a (raised) and t_g, face by
// face, nearest to q0 and plausible at 70 % of the velocity limits, with the
// joint velocities that move the gripper with the block; only faces whose
// open fingers clear the `others` at the grasp (finger_clearance.h). The
// first duration with a plausible grasp, or with skip > 0 the one after
// `skip` such durations (for a retry). Only the faces whose bit is set in
// face_mask (bit k: face k) are tried. With another arm's occupancy, the
// durations are every 0.1 s, a face counts only if its grasp window (the
// approach point, the grasp, the co-moving end and 5 cm up 0.3 s later,
// each at its time) keeps the own arm's radii from it, and a retry starts
// 0.3 s past the last duration that had one: a grasp is planned only into a
// window the forecast leaves clear. False if none (*blocked_by_other_arm,
// if given, true when some duration had a plausible grasp whose window the
// forecast did not leave clear).
bool ColdStartGuess(const LynxModel& model, const InterceptionOptions& options,
                    const JointVector& q0, double t0, const BlockMotion& block,
                    const std::vector<const BlockMotion*>& others, Eigen::VectorXd* x0, int* face,
                    int skip = 0, unsigned face_mask = kAllFaces,
                    const ArmOccupancy* other_arm = nullptr, bool* blocked_by_other_arm = nullptr,
                    const JointVector& qd0 = JointVector::Zero());

}  // namespace lynxstack::ocp::internal
