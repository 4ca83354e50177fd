#pragma once

// Internal to lynxstack::ocp: what the interception and the point-to-point
// problems share. Both are a chain of QuinticSegments whose two inner end
// states and one duration are the 21 decision variables, with inequalities
// sampled on a grid of normalised times per segment that a check pass
// refines (docs/ARCHITECTURE.md). The Ipopt adapter and the refine loop
// (ipopt_runner.h) and the SLSQP peer see only this interface.

#include <Eigen/Core>
#include <array>
#include <functional>
#include <tuple>
#include <utility>
#include <vector>

#include "lynxstack/core/forward_kinematics.h"
#include "lynxstack/core/lynx_model.h"
#include "lynxstack/ocp/arm_occupancy.h"
#include "lynxstack/ocp/planning.h"
#include "lynxstack/ocp/quintic_segment.h"

namespace lynxstack::ocp::internal {

inline constexpr int kNumVariables = 21;  // two end states (q, qd) and a duration
inline constexpr int kT = 20;
inline constexpr double kNoBound = 1e19;  // Ipopt's (and the SLSQP peer's) "no bound"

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
  // g(x) and, if jacobian is not null, dg/dx (m x 21, dense). With
  // needed_rows, a sample's block of rows none of which is needed may be
  // left zero in both (its kinematics not computed): the differenced
  // Hessian of the Lagrangian skips rows whose multipliers are negligible.
  virtual void Constraints(const Eigen::VectorXd& x, Eigen::VectorXd* g, Eigen::MatrixXd* jacobian,
                           const std::vector<bool>* needed_rows = nullptr) const = 0;
  // The Jacobian's structural non-zeros (entries outside are zero for
  // every x; tests check).
  virtual std::vector<std::pair<int, int>> JacobianStructure() const = 0;
  // The points of the fine check grid, not yet in this NLP's grid, where
  // the trajectory of x breaks a sampled constraint by more than half its
  // margin. Empty: x holds between the samples too.
  virtual SampleGrid Violations(const Eigen::VectorXd& x) const = 0;
  virtual std::vector<RowKey> RowKeys() const = 0;
};

// Whether x is within the NLP's variable bounds, keeps every row within
// `tolerance` of its bounds (Ipopt's constr_viol_tol is the settings'
// tolerance too) and holds between the samples (Violations empty): what a
// solver's accepted solution holds, tested without solving. *violation, if
// not null, is the rows' largest excess over their bounds (0 if none).
bool HoldsEverywhere(const TrajectoryNlp& nlp, const Eigen::VectorXd& x, double tolerance,
                     double* violation = nullptr);

// Kinematic quantities of a configuration the constraints use.
struct Kinematics {
  LynxFramePoses frames;
  LynxJacobian J;
  Eigen::Vector3d p_E, x_E, z_E, e_r, n, o4;
  Kinematics(const LynxModel& model, const JointVector& q);
  // d(o_k)/dq (3 x 5) of DH frame k's origin (2: the elbow, 4: the wrist centre).
  Eigen::Matrix<double, 3, 5> PointJacobian(int k) const;
};

using Mat5x = Eigen::Matrix<double, 5, kNumVariables>;

// Rows of a segment sample's derivatives with respect to x: joint i's row
// has d_q0 at column q0_col + i, and so on; a column of -1 means that end
// value is a constant, not a variable.
void FillSegmentRows(const SegmentSample& s, int q0_col, int v0_col, int q1_col, int v1_col,
                     int t_col, Mat5x* rows);

// Where a segment's end values and duration sit in x: columns of (q0, v0,
// q1, v1) and T, -1 for the constants.
struct SegmentColumns {
  int q0, v0, q1, v1, t;
};

// A sample's 15 joint rows: its q, qd and qdd into g[r, r + 15) and, if
// rows is not null, their derivatives with respect to x ((*rows)[0] for q,
// which the geometric rows chain through, [1] for qd, [2] for qdd).
void JointSampleRows(const SegmentPoint& p, const SegmentColumns& c, int r, Eigen::VectorXd* g,
                     std::array<Mat5x, 3>* rows);

// The joint limits a sampled point keeps, tightened by `fraction` of the
// settings' margin (1 in the NLP's rows, 1/2 in the check pass): position
// within [lo + m r / 2, hi - m r / 2] (r the range), |velocity| and
// |acceleration| within (1 - m) of their limits, m = fraction * margin.
struct SampledLimits {
  JointVector q_lo, q_hi, v, a;
  SampledLimits(const LynxModel& model, const TrajectorySettings& settings, double fraction);
  // These limits widened to take in a segment's given start state (q, qd)
  // where it is in the margin: a start the arm is in (within the hard
  // limits) but beyond the tightened ones would otherwise break the rows
  // at the first samples, which no trajectory from it can meet (a quintic
  // from rest moves 10 s^3 of its way by s: at the check pass's s = 1/32,
  // 0.03 %), and every plan from there was infeasible (a match against the
  // rammer stood 40 s so, its arm parked with the wrist 11 mrad in the
  // margin).
  SampledLimits Including(const JointVector& q, const JointVector& qd) const;
  bool Hold(const SegmentPoint& p) const;
  // The bounds of a sample's 15 joint rows (q, qd, qdd) from row r.
  void SetRowBounds(int r, Eigen::VectorXd* lower, Eigen::VectorXd* upper) const;
};

// Whether any of rows [first, first + count) is needed (all are without a
// mask).
bool AnyRowNeeded(const std::vector<bool>* needed_rows, int first, int count);

// Whether s is one of the grid's points (within 1e-9).
bool InGrid(const std::vector<double>& grid, double s);

// The two corridor rows of a vertical descent or lift, e the gripper's
// offset from the corridor's bottom point and de = de/dx: |e_xy|^2 / R^2
// (bounds [-inf, 1]; divided by R^2 so that Ipopt's absolute constraint
// tolerance is relative to the radius: on m^2 it let 0.1 mm through at
// 5 mm) and e_z (bounds [-1 mm, inf]). g[0..1] and, if dg_dx is not null,
// their Jacobian rows.
void CorridorRows(const Eigen::Vector3d& e, const Eigen::Matrix<double, 3, kNumVariables>& de,
                  double radius_m, double* g, Eigen::Matrix<double, 2, kNumVariables>* dg_dx);
void CorridorBounds(int r, Eigen::VectorXd* lower, Eigen::VectorXd* upper);
// The check pass's corridor test: within R + 1 mm, not 2 mm below.
bool CorridorHolds(const Eigen::Vector3d& e, double radius_m);

// The bounds of x: both end states within the joint position and velocity
// limits, T in [t_min, t_max].
void StateVariableBounds(const LynxModel& model, double t_min, double t_max, Eigen::VectorXd* lower,
                         Eigen::VectorXd* upper);

// The own arm's points kept clear of another arm's forecast occupancy
// (arm_occupancy.h), each with a radius: each finger's pad (fully open) as
// two points along it, the palm's two ends, the wrist centre, the
// forearm's middle and the elbow (the simulator's boxes,
// sim/lynx_multibody.cc, each point's sphere covering its part of them).
// Points fixed in the gripper frame E move with J_v - [R_BE o]x J_w, points
// on a link with the interpolation of its ends' Jacobians.
inline constexpr int kClearancePoints = 9;
struct ClearancePoint {
  Eigen::Vector3d p;
  Eigen::Matrix<double, 3, 5> dp_dq;
  double radius_m;
};
// pad_x_m: the pads' centres from the gripper axis (PadOffsetM).
std::array<ClearancePoint, kClearancePoints> ClearancePoints(const Kinematics& k, double pad_x_m);
// The same points' centres and radii alone, from the frames (the check's:
// no Jacobian).
struct ClearanceSphere {
  Eigen::Vector3d p;
  double radius_m;
};
std::array<ClearanceSphere, kClearancePoints> ClearanceSpheres(const LynxFramePoses& frames,
                                                               double pad_x_m);
double PadOffsetM(const GripperModel& gripper, double gripper_mm);

// The clearance rows of one sample at time t: SoftClearance(p_i, t) minus
// point i's radius (bounds [settings' other_arm_clearance_m, inf]) into
// g[0 .. kClearancePoints), and, if rows is not null, their derivatives
// with respect to x, from dq/dx = Q and dt/dx = dt_dx.
void OccupancyRows(const Kinematics& k, double pad_x_m, double t_s, const ArmOccupancy& occupancy,
                   double* g, const Mat5x* Q = nullptr,
                   const Eigen::Matrix<double, 1, kNumVariables>* dt_dx = nullptr,
                   Eigen::Matrix<double, kClearancePoints, kNumVariables>* rows = nullptr);
// The check pass's test: every point keeps at least the bound.
bool OccupancyHolds(const Kinematics& k, double pad_x_m, double t_s, const ArmOccupancy& occupancy,
                    double bound_m);

// The clearance bound of a plan's rows from a start (q0 at t0): the
// settings' other_arm_clearance_m, or 2 mm less than the start's own soft
// clearance when it starts nearer (the plan cannot begin farther away than
// it is: as SampledLimits::Including, for the start in the margin); and
// half of that in the check pass.
double ClearanceBound(const LynxModel& model, double pad_x_m, const JointVector& q0, double t0_s,
                      const ArmOccupancy& occupancy, const TrajectorySettings& settings);

// The first time in [t_begin, t_end], on a 5 ms grid, at which the
// trajectory (sample(t, &q)) brings a ClearancePoint within its radius of
// the occupancy's capsules (the exact least distance, not the soft one);
// +infinity if none does.
double FirstOccupancyContact(const LynxModel& model, double gripper_mm,
                             const ArmOccupancy* occupancy, double t_begin_s, double t_end_s,
                             const std::function<void(double, JointVector*)>& sample);

// Adds the effort term of the objective for one segment: weight * the
// integral of |qdd|^2, by the rectangle rule on the check grid's K points
// (fixed, so refining the constraint grid does not change the objective),
// to f and, if not null, its gradient.
void AddEffort(const QuinticSegment& segment, const SegmentColumns& columns,
               const TrajectorySettings& settings, double* f, Eigen::VectorXd* gradient);

// The two equalities of a gripper-down pose with its fingers closing
// across the faces whose normal has heading psi: z_E . e_r = 0 and
// x_E . m = 0, m = (-sin psi, cos psi, 0); g[0..1] and their rows
// d/dq (1 x 5 each).
void GripperDownEqualities(const Kinematics& k, double psi, double* g,
                           Eigen::Matrix<double, 2, 5>* dg_dq);

}  // namespace lynxstack::ocp::internal
