#include "point_to_point_nlp.h"

#include <algorithm>
#include <cmath>

#include "lynxstack/core/cube_grasps.h"
#include "lynxstack/core/forward_kinematics.h"
#include "lynxstack/core/geometry.h"
#include "lynxstack/core/inverse_kinematics.h"

namespace lynxstack::ocp::internal {
namespace {

constexpr int kJointAndGeometricRows = 17;  // 15 joint rows, 2 geometric

}  // namespace

PointToPointNlp::PointToPointNlp(const LynxModel& model, const PointToPointOptions& options,
                                 const PointToPointEnds& ends, const SampleGrid& grid,
                                 const ArmOccupancy* other_arm)
    : model_(model),
      options_(options),
      ends_(ends),
      grid_(grid),
      other_arm_(other_arm != nullptr && !other_arm->empty() ? other_arm : nullptr),
      rows_per_sample_(kJointAndGeometricRows + (other_arm_ ? kClearancePoints : 0)),
      pad_x_m_(PadOffsetM(model.gripper, model.gripper.command_max_mm)),
      clearance_bound_m_(other_arm_ ? ClearanceBound(model, pad_x_m_, ends.q0, ends.t0_s,
                                                     *other_arm_, options.trajectory)
                                    : 0.0) {
  grid_.segments.resize(3);
  m_ = 10 + rows_per_sample_ * grid_.points();
}

double PointToPointNlp::SampleTime(int seg, double s, const Eigen::VectorXd& x,
                                   double* dt_dT) const {
  const double t_transfer = ends_.t0_s + ends_.tau_lift_s;
  switch (seg) {
    case 0:
      *dt_dT = 0.0;
      return ends_.t0_s + s * ends_.tau_lift_s;
    case 1:
      *dt_dT = s;
      return t_transfer + s * x[kT];
    default:
      *dt_dT = 1.0;
      return t_transfer + x[kT] + s * ends_.tau_descent_s;
  }
}

SegmentColumns PointToPointNlp::Columns(int segment) {
  switch (segment) {
    case 0:
      return {-1, -1, 0, 5, -1};  // lift: from the given start state
    case 1:
      return {0, 5, 10, 15, kT};  // transfer: free duration T
    default:
      return {10, 15, -1, -1, -1};  // descent: to the target at rest
  }
}

void PointToPointNlp::VariableBounds(Eigen::VectorXd* lower, Eigen::VectorXd* upper) const {
  StateVariableBounds(model_, options_.min_transfer_duration_s, options_.max_transfer_duration_s,
                      lower, upper);
}

void PointToPointNlp::ConstraintBounds(Eigen::VectorXd* lower, Eigen::VectorXd* upper) const {
  lower->setZero(m_);
  upper->setZero(m_);
  // The lift from the given start: its limits take the start in.
  const SampledLimits limits(model_, options_.trajectory, 1.0);
  const SampledLimits lift_limits = limits.Including(ends_.q0, ends_.qd0);
  int r = 10;
  for (int seg = 0; seg < 3; ++seg) {
    for (std::size_t k = 0; k < grid_.segments[std::size_t(seg)].size(); ++k) {
      (seg == 0 ? lift_limits : limits).SetRowBounds(r, lower, upper);
      if (seg == 1) {  // gripper and wrist above the clearance height
        (*lower)[r + 15] = options_.clearance_z_m;
        (*upper)[r + 15] = kNoBound;
        (*lower)[r + 16] = options_.clearance_z_m;
        (*upper)[r + 16] = kNoBound;
      } else {  // within the corridor, not below its bottom
        CorridorBounds(r + 15, lower, upper);
      }
      for (int j = kJointAndGeometricRows; j < rows_per_sample_; ++j) {
        (*lower)[r + j] = clearance_bound_m_;
        (*upper)[r + j] = kNoBound;
      }
      r += rows_per_sample_;
    }
  }
}

PointToPointPlan PointToPointNlp::ToPlan(const Eigen::VectorXd& x) const {
  PointToPointPlan plan;
  plan.t0_s = ends_.t0_s;
  plan.lift = {ends_.q0, ends_.qd0, x.segment<5>(0), x.segment<5>(5), ends_.tau_lift_s};
  plan.transfer = {x.segment<5>(0), x.segment<5>(5), x.segment<5>(10), x.segment<5>(15), x[kT]};
  plan.descent = {x.segment<5>(10), x.segment<5>(15), ends_.q_g, JointVector::Zero(),
                  ends_.tau_descent_s};
  return plan;
}

double PointToPointNlp::Objective(const Eigen::VectorXd& x, Eigen::VectorXd* gradient) const {
  const PointToPointPlan plan = ToPlan(x);
  double f = x[kT];
  if (gradient) {
    gradient->setZero(kNumVariables);
    (*gradient)[kT] = 1.0;
  }
  AddEffort(plan.lift, Columns(0), options_.trajectory, &f, gradient);
  AddEffort(plan.transfer, Columns(1), options_.trajectory, &f, gradient);
  AddEffort(plan.descent, Columns(2), options_.trajectory, &f, gradient);
  return f;
}

void PointToPointNlp::Constraints(const Eigen::VectorXd& x, Eigen::VectorXd* g,
                                  Eigen::MatrixXd* jacobian,
                                  const std::vector<bool>* needed_rows) const {
  g->setZero(m_);
  if (jacobian) jacobian->setZero(m_, kNumVariables);
  // The lift point and the hover point: position and gripper down.
  for (int point = 0; point < 2; ++point) {
    const int col = point == 0 ? 0 : 10, row = 5 * point;
    const Kinematics k(model_, x.segment<5>(col));
    const Eigen::Vector3d& p = point == 0 ? ends_.p_start : ends_.p_target;
    const Eigen::Vector3d target(p.x(), p.y(), point == 0 ? ends_.z_lift : ends_.z_hover);
    g->segment<3>(row) = k.p_E - target;
    Eigen::Matrix<double, 2, 5> D;
    GripperDownEqualities(k, point == 0 ? ends_.yaw_start : ends_.yaw_target, g->data() + row + 3,
                          &D);
    if (jacobian) {
      jacobian->block<3, 5>(row, col) = k.J.topRows<3>();
      jacobian->block<2, 5>(row + 3, col) = D;
    }
  }
  const PointToPointPlan plan = ToPlan(x);
  std::array<Mat5x, 3> joint_rows;
  int r = 10;
  for (int seg = 0; seg < 3; ++seg) {
    const QuinticSegment& s = seg == 0 ? plan.lift : seg == 1 ? plan.transfer : plan.descent;
    const SegmentColumns c = Columns(seg);
    for (const double sk : grid_.segments[std::size_t(seg)]) {
      if (!AnyRowNeeded(needed_rows, r, rows_per_sample_)) {
        r += rows_per_sample_;
        continue;
      }
      const SegmentPoint p = s.At(sk);
      JointSampleRows(p, c, r, g, jacobian ? &joint_rows : nullptr);
      if (jacobian) {
        for (int kind = 0; kind < 3; ++kind)
          jacobian->middleRows<5>(r + 5 * kind) = joint_rows[std::size_t(kind)];
      }
      const Mat5x& Q = joint_rows[0];
      const Kinematics k(model_, p.q.value);
      if (seg == 1) {
        (*g)[r + 15] = k.p_E.z();
        (*g)[r + 16] = k.o4.z();
        if (jacobian) {
          jacobian->row(r + 15) = k.J.row(2) * Q;
          jacobian->row(r + 16) = k.PointJacobian(4).row(2) * Q;
        }
      } else {
        const Eigen::Vector3d e = k.p_E - (seg == 0 ? ends_.p_start : ends_.p_target);
        Eigen::Matrix<double, 3, kNumVariables> de =
            Eigen::Matrix<double, 3, kNumVariables>::Zero();
        if (jacobian) de = k.J.topRows<3>() * Q;
        Eigen::Matrix<double, 2, kNumVariables> rows2;
        CorridorRows(e, de, options_.corridor_radius_m, g->data() + r + 15,
                     jacobian ? &rows2 : nullptr);
        if (jacobian) jacobian->middleRows<2>(r + 15) = rows2;
      }
      if (other_arm_) {
        Eigen::Matrix<double, 1, kNumVariables> dt_dx =
            Eigen::Matrix<double, 1, kNumVariables>::Zero();
        const double t = SampleTime(seg, sk, x, &dt_dx[kT]);
        Eigen::Matrix<double, kClearancePoints, kNumVariables> rows5;
        OccupancyRows(k, pad_x_m_, t, *other_arm_, g->data() + r + kJointAndGeometricRows,
                      jacobian ? &Q : nullptr, &dt_dx, jacobian ? &rows5 : nullptr);
        if (jacobian) jacobian->middleRows<kClearancePoints>(r + kJointAndGeometricRows) = rows5;
      }
      r += rows_per_sample_;
    }
  }
}

std::vector<std::pair<int, int>> PointToPointNlp::JacobianStructure() const {
  std::vector<std::pair<int, int>> nz;
  for (int r = 0; r < 10; ++r) {
    for (int c = 0; c < 5; ++c) nz.emplace_back(r, (r < 5 ? 0 : 10) + c);
  }
  int r = 10;
  for (int seg = 0; seg < 3; ++seg) {
    const SegmentColumns c = Columns(seg);
    // Columns of joint i's rows, increasing; the geometric rows touch all
    // the joints' columns.
    const auto joint_cols = [&c](int i) {
      std::vector<int> cols;
      for (const int base : {c.q0, c.v0, c.q1, c.v1}) {
        if (base >= 0) cols.push_back(base + i);
      }
      if (c.t >= 0) cols.push_back(c.t);
      return cols;
    };
    std::vector<int> all;
    for (int i = 0; i < 5; ++i) {
      for (const int col : joint_cols(i)) all.push_back(col);
    }
    std::sort(all.begin(), all.end());
    all.erase(std::unique(all.begin(), all.end()), all.end());
    for (std::size_t k = 0; k < grid_.segments[std::size_t(seg)].size(); ++k) {
      for (int kind = 0; kind < 3; ++kind) {
        for (int i = 0; i < 5; ++i, ++r) {
          for (const int col : joint_cols(i)) nz.emplace_back(r, col);
        }
      }
      for (int j = 0; j < 2; ++j, ++r) {
        for (const int col : all) nz.emplace_back(r, col);
      }
      // The clearance rows: the configuration's columns and, through the
      // sample's time, T (the transfer's and the descent's).
      std::vector<int> timed = all;
      if (seg == 2) timed.push_back(kT);
      std::sort(timed.begin(), timed.end());
      for (int j = kJointAndGeometricRows; j < rows_per_sample_; ++j, ++r) {
        for (const int col : timed) nz.emplace_back(r, col);
      }
    }
  }
  return nz;
}

std::vector<RowKey> PointToPointNlp::RowKeys() const {
  std::vector<RowKey> keys;
  for (int j = 0; j < 10; ++j) keys.emplace_back(0, 0.0, j);
  for (int seg = 0; seg < 3; ++seg) {
    for (const double sk : grid_.segments[std::size_t(seg)]) {
      for (int j = 0; j < rows_per_sample_; ++j) keys.emplace_back(1 + seg, sk, j);
    }
  }
  return keys;
}

SampleGrid PointToPointNlp::Violations(const Eigen::VectorXd& x) const {
  const PointToPointPlan plan = ToPlan(x);
  const TrajectorySettings& ts = options_.trajectory;
  // Half the NLP's tightening, as interception_nlp.cc's check.
  const SampledLimits limits(model_, ts, 0.5);
  const SampledLimits lift_limits = limits.Including(ends_.q0, ends_.qd0);
  const int K = ts.check_samples_per_segment;
  SampleGrid out;
  out.segments.resize(3);
  for (int seg = 0; seg < 3; ++seg) {
    const QuinticSegment& s = seg == 0 ? plan.lift : seg == 1 ? plan.transfer : plan.descent;
    const std::vector<double>& grid = grid_.segments[std::size_t(seg)];
    for (int k = 1; k < K; ++k) {
      const double sk = double(k) / K;
      if (InGrid(grid, sk)) continue;
      const SegmentPoint p = s.At(sk);
      bool bad = !(seg == 0 ? lift_limits : limits).Hold(p);
      if (!bad) {
        const Kinematics kin(model_, p.q.value);
        if (seg == 1) {
          bad = std::min(kin.p_E.z(), kin.o4.z()) < options_.clearance_z_m - 0.001;
        } else {
          const Eigen::Vector3d e = kin.p_E - (seg == 0 ? ends_.p_start : ends_.p_target);
          bad = !CorridorHolds(e, options_.corridor_radius_m);
        }
        double unused;
        if (!bad && other_arm_)
          bad = !OccupancyHolds(kin, pad_x_m_, SampleTime(seg, sk, x, &unused), *other_arm_,
                                0.5 * clearance_bound_m_);
      }
      if (bad) out.segments[std::size_t(seg)].push_back(sk);
    }
  }
  return out;
}

namespace {

// The gripper points down within 5 degrees: z_E . (-e_z) >= cos 5 deg.
bool GripperDown(const Eigen::Matrix3d& R_BE) {
  return -R_BE(2, 2) >= std::cos(5.0 * M_PI / 180.0);
}

// The heading of the gripper's x axis (the fingers' closing direction).
double Heading(const Eigen::Matrix3d& R_BE) { return std::atan2(R_BE(1, 0), R_BE(0, 0)); }

}  // namespace

PlanStatus MakePointToPointEnds(const LynxModel& model, const PointToPointOptions& options,
                                const JointVector& q0, const JointVector& qd0, double t0,
                                const Eigen::Isometry3d& X_BE_target, PointToPointEnds* ends,
                                std::string* message) {
  message->clear();
  const Eigen::Isometry3d X_BE_start = EndEffectorPose(model, q0);
  if (!GripperDown(X_BE_start.linear())) {
    *message = "the start is not gripper-down (within 5 degrees)";
    return PlanStatus::kInvalidInput;
  }
  if (!GripperDown(X_BE_target.linear())) {
    *message = "the target is not gripper-down (within 5 degrees)";
    return PlanStatus::kInvalidInput;
  }
  ends->q0 = q0;
  ends->qd0 = qd0;
  ends->t0_s = t0;
  IkOptions ik;
  ik.q_reference = q0;
  const IkResult target = SolveIk(model, X_BE_target, ik);
  if (!target.exact()) {
    *message = "the target pose has no exact inverse kinematics";
    return PlanStatus::kNoStart;
  }
  ends->q_g = target.solutions.front();
  ends->p_start = X_BE_start.translation();
  ends->p_target = EndEffectorPose(model, ends->q_g).translation();
  ends->yaw_start = Heading(X_BE_start.linear());
  ends->yaw_target = Heading(X_BE_target.linear());
  ends->z_lift = std::max(ends->p_start.z() + options.lift_height_m, options.clearance_z_m);
  ends->z_hover = std::max(ends->p_target.z() + options.approach_height_m, options.clearance_z_m);
  ends->tau_lift_s = std::max(options.min_vertical_duration_s,
                              (ends->z_lift - ends->p_start.z()) / options.vertical_speed_m_per_s);
  ends->tau_descent_s =
      std::max(options.min_vertical_duration_s,
               (ends->z_hover - ends->p_target.z()) / options.vertical_speed_m_per_s);
  return PlanStatus::kSolved;
}

bool LiftAndHoverConfigurations(const LynxModel& model, const PointToPointEnds& ends,
                                JointVector* q_l, JointVector* q_h) {
  IkOptions ik;
  ik.q_reference = ends.q0;
  const IkResult lift =
      SolveIk(model,
              MakePose(TopGraspRotation(ends.yaw_start),
                       Eigen::Vector3d(ends.p_start.x(), ends.p_start.y(), ends.z_lift)),
              ik);
  ik.q_reference = ends.q_g;
  const IkResult hover =
      SolveIk(model,
              MakePose(TopGraspRotation(ends.yaw_target),
                       Eigen::Vector3d(ends.p_target.x(), ends.p_target.y(), ends.z_hover)),
              ik);
  if (!lift.exact() || !hover.exact()) return false;
  *q_l = lift.solutions.front();
  *q_h = hover.solutions.front();
  return true;
}

Eigen::VectorXd RestToRestTransfer(const LynxModel& model, const PointToPointOptions& options,
                                   const JointVector& q_l, const JointVector& q_h,
                                   double fraction) {
  const JointVector d = (q_h - q_l).cwiseAbs();
  double T = options.min_transfer_duration_s;
  for (int i = 0; i < kNumArmJoints; ++i) {
    T = std::max(T, 1.875 * d[i] / (fraction * model.limits[i].velocity_rad_per_s));
    T = std::max(T,
                 std::sqrt(5.7735 * d[i] / (fraction * options.trajectory.acceleration_limits[i])));
  }
  Eigen::VectorXd x(kNumVariables);
  x.segment<5>(0) = q_l;
  x.segment<5>(5).setZero();
  x.segment<5>(10) = q_h;
  x.segment<5>(15).setZero();
  x[kT] = std::min(T, options.max_transfer_duration_s);
  return x;
}

bool PointToPointStartGuess(const LynxModel& model, const PointToPointOptions& options,
                            const PointToPointEnds& ends, Eigen::VectorXd* x0) {
  JointVector q_l, q_h;
  if (!LiftAndHoverConfigurations(model, ends, &q_l, &q_h)) return false;
  *x0 = RestToRestTransfer(model, options, q_l, q_h, kStartGuessFractionOfLimits);
  return true;
}

Eigen::VectorXd PointToPointClosedForm(const LynxModel& model, const PointToPointOptions& options,
                                       const JointVector& q_l, const JointVector& q_h) {
  Eigen::VectorXd x =
      RestToRestTransfer(model, options, q_l, q_h, 0.999 * (1.0 - options.trajectory.limit_margin));
  // At rest at both points the objective is T + c / T^3 + (the lift's and
  // the descent's efforts, fixed): a rest-to-rest quintic's effort over T
  // is its effort over 1 s divided by T^3 (qdd scales as 1 / T^2, the
  // quadrature's step as T). Convex in T, least at T* = (3 c)^(1/4).
  double c = 0.0;
  AddEffort({q_l, JointVector::Zero(), q_h, JointVector::Zero(), 1.0}, {-1, -1, -1, -1, -1},
            options.trajectory, &c, nullptr);
  x[kT] = std::clamp(std::max(x[kT], std::pow(3.0 * c, 0.25)), options.min_transfer_duration_s,
                     options.max_transfer_duration_s);
  return x;
}

}  // namespace lynxstack::ocp::internal
