#pragma once

// Internal to lynxstack::ocp: the interception NLP of interception.h,
// evaluated with Eigen (no Ipopt types): values, bounds, exact gradient and
// dense constraint Jacobian.

#include <tuple>
#include <vector>

#include <Eigen/Core>

#include "lynxstack/core/lynx_model.h"
#include "lynxstack/ocp/block_motion.h"
#include "lynxstack/ocp/interception.h"

namespace lynxstack::ocp::internal {

inline constexpr int kNumVariables = 21;  // q_a, qd_a, q_g, qd_g, T
inline constexpr int kT = 20;

// Where the sampled inequalities are imposed: normalised times s in (0, 1)
// of the approach and the descent segments, each list increasing.
struct SampleGrid {
  std::vector<double> approach, descent;
  // s = k / K, k = 1 .. K - 1, on both segments.
  static SampleGrid Uniform(int samples_per_segment);
  // The union (each list sorted, duplicates within 1e-12 dropped).
  SampleGrid Merged(const SampleGrid& more) const;
  bool empty() const { return approach.empty() && descent.empty(); }
};

// A constraint row's identity across grids: (part, s, index within the
// part's block). part 0: the 20 equalities; 1: an approach sample; 2: a
// descent sample; 3: the co-moving rows. For carrying multipliers over when
// the grid is refined.
using RowKey = std::tuple<int, double, int>;

class InterceptionNlp {
 public:
  InterceptionNlp(const LynxModel& model, const InterceptionOptions& options, const JointVector& q0,
                  const JointVector& qd0, double t0_s, const BlockMotion& block, int face_index,
                  const SampleGrid& grid);

  int num_constraints() const { return m_; }
  void VariableBounds(Eigen::VectorXd* lower, Eigen::VectorXd* upper) const;
  void ConstraintBounds(Eigen::VectorXd* lower, Eigen::VectorXd* upper) const;

  double Objective(const Eigen::VectorXd& x, Eigen::VectorXd* gradient) const;
  // g(x) and, if jacobian is not null, dg/dx (m x 21, dense).
  void Constraints(const Eigen::VectorXd& x, Eigen::VectorXd* g, Eigen::MatrixXd* jacobian) const;

  InterceptionPlan ToPlan(const Eigen::VectorXd& x) const;

  // The check pass: the points of a uniform grid of
  // options.check_samples_per_segment per segment, not already in this
  // NLP's grid, where the trajectory of x breaks a sampled constraint by more
  // than half its margin (joint limits at (1 - margin / 2), the keep-out and
  // the corridor by 1 mm). Empty: x is good between the samples too.
  SampleGrid Violations(const Eigen::VectorXd& x) const;

  std::vector<RowKey> RowKeys() const;
  const SampleGrid& grid() const { return grid_; }

  // The Jacobian's structural non-zeros, row by row (each row's columns in
  // increasing order): joint-sample rows touch only their joint's end
  // values (and T), kinematic rows their configuration's variables and T.
  // Entries outside it are zero for every x (a test checks).
  std::vector<std::pair<int, int>> JacobianStructure() const;

 private:
  using RowBlock = Eigen::Matrix<double, Eigen::Dynamic, kNumVariables>;
  // The ten pose and velocity equalities at configuration q(x), velocity
  // qd(x) and block time t(x).
  void PoseEqualities(const JointVector& q, const Eigen::Matrix<double, 5, kNumVariables>& Q,
                      const JointVector& qd, const Eigen::Matrix<double, 5, kNumVariables>& Qd,
                      double t, double height, double* g, Eigen::Ref<RowBlock> J) const;

  LynxModel model_;
  InterceptionOptions options_;
  JointVector q0_, qd0_;
  double t0_;
  const BlockMotion& block_;
  int face_;
  SampleGrid grid_;
  int m_ = 0;
};

// A starting point: tries approach durations 0.5 to 2.5 s; at each, the top
// grasps of the block's predicted poses at t_a (raised) and t_g, face by
// face, nearest to q0 and plausible at 70 % of the velocity limits, with the
// joint velocities that move the gripper with the block. False if none.
bool ColdStartGuess(const LynxModel& model, const InterceptionOptions& options,
                    const JointVector& q0, double t0, const BlockMotion& block, Eigen::VectorXd* x0,
                    int* face);

}  // namespace lynxstack::ocp::internal
