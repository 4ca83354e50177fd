#pragma once

// Internal to lynxstack::ocp: what the interception and the point-to-point
// problems share. Both are a chain of QuinticSegments whose two inner end
// states and one duration are the 21 decision variables, with inequalities
// sampled on a grid of normalised times per segment that a check pass
// refines (docs/ARCHITECTURE.md). The Ipopt adapter and the refine loop
// (ipopt_runner.h) and the SLSQP peer see only this interface.

#include <tuple>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "lynxstack/core/forward_kinematics.h"
#include "lynxstack/core/lynx_model.h"
#include "lynxstack/ocp/quintic_segment.h"

namespace lynxstack::ocp::internal {

inline constexpr int kNumVariables = 21;  // two end states (q, qd) and a duration
inline constexpr int kT = 20;

// Normalised times s in (0, 1) where each segment's inequalities are
// imposed, each list increasing.
struct SampleGrid {
  std::vector<std::vector<double>> segments;
  // s = k / K, k = 1 .. K - 1, on each of `count` segments.
  static SampleGrid Uniform(int count, int samples_per_segment);
  // The union, segment by segment (duplicates within 1e-12 dropped).
  SampleGrid Merged(const SampleGrid& more) const;
  bool empty() const;
  int points() const;
};

// A constraint row's identity across grids: (part, s, index within the
// part's block); for carrying multipliers over when the grid is refined.
using RowKey = std::tuple<int, double, int>;

class TrajectoryNlp {
 public:
  virtual ~TrajectoryNlp() = default;
  virtual int num_constraints() const = 0;
  // Rows [0, num_equalities()) are equalities (bounds [0, 0]).
  virtual int num_equalities() const = 0;
  virtual void VariableBounds(Eigen::VectorXd* lower, Eigen::VectorXd* upper) const = 0;
  virtual void ConstraintBounds(Eigen::VectorXd* lower, Eigen::VectorXd* upper) const = 0;
  virtual double Objective(const Eigen::VectorXd& x, Eigen::VectorXd* gradient) const = 0;
  // g(x) and, if jacobian is not null, dg/dx (m x 21, dense).
  virtual void Constraints(const Eigen::VectorXd& x, Eigen::VectorXd* g,
                           Eigen::MatrixXd* jacobian) const = 0;
  // The Jacobian's structural non-zeros (entries outside are zero for
  // every x; tests check).
  virtual std::vector<std::pair<int, int>> JacobianStructure() const = 0;
  // The points of the fine check grid, not yet in this NLP's grid, where
  // the trajectory of x breaks a sampled constraint by more than half its
  // margin. Empty: x holds between the samples too.
  virtual SampleGrid Violations(const Eigen::VectorXd& x) const = 0;
  virtual std::vector<RowKey> RowKeys() const = 0;
};

// Kinematic quantities of a configuration the constraints use.
struct Kinematics {
  LynxFramePoses frames;
  LynxJacobian J;
  Eigen::Vector3d p_E, x_E, z_E, e_r, n, o4;
  Kinematics(const LynxModel& model, const JointVector& q);
  // d(o4)/dq (3 x 5): the wrist centre's Jacobian.
  Eigen::Matrix<double, 3, 5> WristJacobian() const;
};

using Mat5x = Eigen::Matrix<double, 5, kNumVariables>;

// Rows of a segment sample's derivatives with respect to x: joint i's row
// has d_q0 at column q0_col + i, and so on; a column of -1 means that end
// value is a constant, not a variable.
void FillSegmentRows(const SegmentSample& s, int q0_col, int v0_col, int q1_col, int v1_col,
                     int t_col, Mat5x* rows);

// The two equalities of a gripper-down pose with its fingers closing
// across the faces whose normal has heading psi: z_E . e_r = 0 and
// x_E . m = 0, m = (-sin psi, cos psi, 0); g[0..1] and their rows
// d/dq (1 x 5 each).
void GripperDownEqualities(const Kinematics& k, double psi, double* g,
                           Eigen::Matrix<double, 2, 5>* dg_dq);

}  // namespace lynxstack::ocp::internal
