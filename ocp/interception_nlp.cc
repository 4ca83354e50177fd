#include "interception_nlp.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "finger_clearance.h"
#include "lynxstack/core/cube_grasps.h"
#include "lynxstack/core/forward_kinematics.h"
#include "lynxstack/core/geometry.h"
#include "lynxstack/core/inverse_kinematics.h"

namespace lynxstack::ocp::internal {
namespace {

// Where the approach (from the fixed start to the approach point, over T)
// and the descent (approach point to grasp) take their ends from x.
constexpr SegmentColumns kColumns[2] = {{-1, -1, 0, 5, kT}, {0, 5, 10, 15, -1}};

}  // namespace

InterceptionNlp::InterceptionNlp(const LynxModel& model, const InterceptionOptions& options,
                                 const JointVector& q0, const JointVector& qd0, double t0_s,
                                 const BlockMotion& block, int face_index, const SampleGrid& grid,
                                 const ArmOccupancy* other_arm)
    : model_(model),
      options_(options),
      q0_(q0),
      qd0_(qd0),
      t0_(t0_s),
      block_(block),
      face_(face_index),
      grid_(grid),
      other_arm_(other_arm != nullptr && !other_arm->empty() ? other_arm : nullptr),
      clearance_rows_(other_arm_ ? kClearancePoints : 0),
      pad_x_m_(PadOffsetM(model.gripper, options.approach_gripper_mm)),
      clearance_bound_m_(
          other_arm_ ? ClearanceBound(model, pad_x_m_, q0, t0_s, *other_arm_, options.trajectory)
                     : 0.0) {
  m_ = 20 + 1 + 5;
  m_ += (15 + kKeepOutPoints + clearance_rows_) * int(grid_.segments[0].size());
  m_ += (17 + clearance_rows_) * int(grid_.segments[1].size());
}

void InterceptionNlp::VariableBounds(Eigen::VectorXd* lower, Eigen::VectorXd* upper) const {
  StateVariableBounds(model_, options_.min_approach_duration_s, options_.max_approach_duration_s,
                      lower, upper);
}

void InterceptionNlp::ConstraintBounds(Eigen::VectorXd* lower, Eigen::VectorXd* upper) const {
  lower->setZero(m_);
  upper->setZero(m_);
  // The approach from the given start: its limits take the start in.
  const SampledLimits limits(model_, options_.trajectory, 1.0);
  const SampledLimits approach_limits = limits.Including(q0_, qd0_);
  int r = 20;  // the equalities have [0, 0]
  for (int seg = 0; seg < 2; ++seg) {
    for (std::size_t k = 0; k < grid_.segments[std::size_t(seg)].size(); ++k) {
      (seg == 0 ? approach_limits : limits).SetRowBounds(r, lower, upper);
      r += 15;
      if (seg == 0) {
        for (int j = 0; j < kKeepOutPoints; ++j, ++r) {
          (*lower)[r] = options_.keep_out_z_m;
          (*upper)[r] = kNoBound;
        }
      } else {
        CorridorBounds(r, lower, upper);
        r += 2;
      }
      for (int j = 0; j < clearance_rows_; ++j, ++r) {
        (*lower)[r] = clearance_bound_m_;
        (*upper)[r] = kNoBound;
      }
    }
  }
  (*lower)[r] = -kNoBound;
  (*upper)[r] = 1.0;  // |e|^2 / tol^2
  r += 1;
  lower->segment<5>(r) = model_.lower_limits();
  upper->segment<5>(r) = model_.upper_limits();
}

double InterceptionNlp::Objective(const Eigen::VectorXd& x, Eigen::VectorXd* gradient) const {
  const InterceptionPlan plan = ToPlan(x);
  double f = x[kT];
  if (gradient) {
    gradient->setZero(kNumVariables);
    (*gradient)[kT] = 1.0;
  }
  AddEffort(plan.approach, kColumns[0], options_.trajectory, &f, gradient);
  AddEffort(plan.descent, kColumns[1], options_.trajectory, &f, gradient);
  return f;
}

void InterceptionNlp::PoseEqualities(const JointVector& q, const Mat5x& Q, const JointVector& qd,
                                     const Mat5x& Qd, double t, double height, double* g,
                                     Eigen::Ref<RowBlock> J) const {
  const Kinematics k(model_, q);
  const Eigen::Vector3d e_z = Eigen::Vector3d::UnitZ();
  const double psi = block_.Yaw(t) + face_ * M_PI / 2;
  const double psi_dot = block_.YawRate(t);
  const Eigen::Vector3d m_dot = psi_dot * Eigen::Vector3d(-std::cos(psi), -std::sin(psi), 0.0);
  const Eigen::Matrix<double, 3, 5> Jv = k.J.topRows<3>(), Jw = k.J.bottomRows<3>();
  const LynxJacobian D = TwistJacobianWrtQ(model_, q, qd);
  const Eigen::Vector3d v = Jv * qd, w = Jw * qd;
  // dt/dx: t = t0 + T (+ const) for both points.
  Eigen::Matrix<double, 1, kNumVariables> dt = Eigen::Matrix<double, 1, kNumVariables>::Zero();
  dt[kT] = 1.0;

  // Position.
  const Eigen::Vector3d p_target = block_.Position(t) + height * e_z;
  for (int i = 0; i < 3; ++i) g[i] = k.p_E[i] - p_target[i];
  J.topRows<3>() = Jv * Q - block_.Velocity(t) * dt;
  // Gripper down, fingers across the chosen faces (z_E . e_r = 0,
  // x_E . m(t) = 0); m turns with the block.
  Eigen::Matrix<double, 2, 5> down;
  GripperDownEqualities(k, psi, g + 3, &down);
  J.row(3) = down.row(0) * Q;
  J.row(4) = down.row(1) * Q + k.x_E.dot(m_dot) * dt;
  // Linear velocity of the gripper = the block's.
  const Eigen::Vector3d v_block = block_.Velocity(t);
  for (int i = 0; i < 3; ++i) g[5 + i] = v[i] - v_block[i];
  J.middleRows<3>(5) = D.topRows<3>() * Q + Jv * Qd - block_.Acceleration(t) * dt;
  // Angular velocity: no tilting (omega . n = 0), turning with the block.
  const Eigen::Matrix<double, 3, kNumVariables> dw = D.bottomRows<3>() * Q + Jw * Qd;
  g[8] = w.dot(k.n);
  J.row(8) = k.n.transpose() * dw;
  J.row(8) += -w.dot(k.e_r) * Q.row(0);  // dn/dq1 = -e_r
  g[9] = w.dot(e_z) - psi_dot;
  J.row(9) = e_z.transpose() * dw - block_.YawAcceleration(t) * dt;
}

void InterceptionNlp::Constraints(const Eigen::VectorXd& x, Eigen::VectorXd* g,
                                  Eigen::MatrixXd* jacobian,
                                  const std::vector<bool>* needed_rows) const {
  g->setZero(m_);
  RowBlock Jfull;
  if (jacobian) Jfull.setZero(m_, kNumVariables);
  const InterceptionPlan plan = ToPlan(x);
  const double t_a = t0_ + x[kT];
  const double tau_d = options_.descent_duration_s;
  const JointVector qa = x.segment<5>(0), va = x.segment<5>(5), qg = x.segment<5>(10),
                    vg = x.segment<5>(15);
  Mat5x Q = Mat5x::Zero(), Qd = Mat5x::Zero();
  RowBlock scratch(10, kNumVariables);
  // Approach and grasp equalities.
  for (int point = 0; point < 2; ++point) {
    Q.setZero();
    Qd.setZero();
    const int base = point == 0 ? 0 : 10;
    for (int i = 0; i < 5; ++i) {
      Q(i, base + i) = 1.0;
      Qd(i, base + 5 + i) = 1.0;
    }
    const double t = point == 0 ? t_a : t_a + tau_d;
    const double h = point == 0 ? options_.approach_height_m : 0.0;
    PoseEqualities(point == 0 ? qa : qg, Q, point == 0 ? va : vg, Qd, t, h, g->data() + base,
                   scratch);
    if (jacobian) Jfull.middleRows(base, 10) = scratch;
  }
  int r = 20;
  std::array<Mat5x, 3> joint_rows;
  Eigen::Matrix<double, 1, kNumVariables> dt = Eigen::Matrix<double, 1, kNumVariables>::Zero();
  dt[kT] = 1.0;
  for (int seg = 0; seg < 2; ++seg) {
    const QuinticSegment& s = seg == 0 ? plan.approach : plan.descent;
    const int block_rows = 15 + (seg == 0 ? kKeepOutPoints : 2) + clearance_rows_;
    for (const double sk : seg == 0 ? grid_.segments[0] : grid_.segments[1]) {
      if (!AnyRowNeeded(needed_rows, r, block_rows)) {
        r += block_rows;
        continue;
      }
      const SegmentPoint p = s.At(sk);
      JointSampleRows(p, kColumns[seg], r, g, jacobian ? &joint_rows : nullptr);
      if (jacobian) {
        for (int kind = 0; kind < 3; ++kind)
          Jfull.middleRows<5>(r + 5 * kind) = joint_rows[std::size_t(kind)];
        Q = joint_rows[0];
      }
      r += 15;
      if (seg == 0) {
        // The gripper, the wrist centre and the elbow over the table.
        const Kinematics kin(model_, p.q.value);
        const std::array<Eigen::Vector3d, kKeepOutPoints> points = {
            kin.p_E, kin.o4, kin.frames.X_BF[2].translation()};
        const std::array<Eigen::Matrix<double, 3, 5>, kKeepOutPoints> jacobians = {
            kin.J.topRows<3>(), kin.PointJacobian(4), kin.PointJacobian(2)};
        for (int j = 0; j < kKeepOutPoints; ++j, ++r) {
          if (!jacobian) {
            (*g)[r] = KeepOutRow(points[std::size_t(j)], nullptr, nullptr);
            continue;
          }
          const Eigen::Matrix<double, 3, kNumVariables> dp = jacobians[std::size_t(j)] * Q;
          Eigen::Matrix<double, 1, kNumVariables> row;
          (*g)[r] = KeepOutRow(points[std::size_t(j)], &dp, &row);
          Jfull.row(r) = row;
        }
      }
      if (seg == 1) {
        const double t = t_a + sk * tau_d;
        const Kinematics kin(model_, p.q.value);
        const Eigen::Vector3d e = kin.p_E - block_.Position(t);
        Eigen::Matrix<double, 3, kNumVariables> de =
            Eigen::Matrix<double, 3, kNumVariables>::Zero();
        if (jacobian) de = kin.J.topRows<3>() * Q - block_.Velocity(t) * dt;
        Eigen::Matrix<double, 2, kNumVariables> rows2;
        CorridorRows(e, de, options_.corridor_radius_m, g->data() + r, jacobian ? &rows2 : nullptr);
        if (jacobian) Jfull.middleRows<2>(r) = rows2;
        r += 2;
      }
      if (other_arm_) {
        // At t = t0 + s T on the approach, t_a + s tau_d on the descent.
        const double t = seg == 0 ? t0_ + sk * x[kT] : t_a + sk * tau_d;
        Eigen::Matrix<double, 1, kNumVariables> dt_dx = dt;
        if (seg == 0) dt_dx[kT] = sk;
        Eigen::Matrix<double, kClearancePoints, kNumVariables> rows5;
        OccupancyRows(Kinematics(model_, p.q.value), pad_x_m_, t, *other_arm_, g->data() + r,
                      jacobian ? &Q : nullptr, &dt_dx, jacobian ? &rows5 : nullptr);
        if (jacobian) Jfull.middleRows<kClearancePoints>(r) = rows5;
        r += kClearancePoints;
      }
    }
  }
  // Co-moving: still on the block after tau_c.
  const double tau_c = options_.co_move_duration_s;
  const JointVector qc = qg + tau_c * vg;
  Mat5x Qc = Mat5x::Zero();
  for (int i = 0; i < 5; ++i) {
    Qc(i, 10 + i) = 1.0;
    Qc(i, 15 + i) = tau_c;
  }
  {
    const double t = t_a + tau_d + tau_c;
    const Kinematics kin(model_, qc);
    const Eigen::Vector3d e = kin.p_E - block_.Position(t);
    const double inv_tol2 = 1.0 / (options_.co_move_tolerance_m * options_.co_move_tolerance_m);
    (*g)[r] = e.squaredNorm() * inv_tol2;  // normalised, as the corridor's
    if (jacobian) {
      Jfull.row(r) =
          2.0 * inv_tol2 * e.transpose() * (kin.J.topRows<3>() * Qc - block_.Velocity(t) * dt);
    }
    r += 1;
    g->segment<5>(r) = qc;
    if (jacobian) Jfull.middleRows<5>(r) = Qc;
  }
  if (jacobian) *jacobian = Jfull;
}

std::vector<std::pair<int, int>> InterceptionNlp::JacobianStructure() const {
  std::vector<std::pair<int, int>> nz;
  const auto add = [&nz](int row, std::initializer_list<int> cols) {
    for (const int c : cols) nz.emplace_back(row, c);
  };
  const auto add_range = [&nz](int row, int first, int last) {  // [first, last)
    for (int c = first; c < last; ++c) nz.emplace_back(row, c);
  };
  int r = 0;
  for (int point = 0; point < 2; ++point) {
    for (int k = 0; k < 10; ++k, ++r) {
      add_range(r, point * 10, point * 10 + 10);
      add(r, {kT});
    }
  }
  for (int seg = 0; seg < 2; ++seg) {
    for (std::size_t k = 0; k < grid_.segments[std::size_t(seg)].size(); ++k) {
      for (int kind = 0; kind < 3; ++kind) {  // q, qd, qdd
        for (int i = 0; i < 5; ++i, ++r) {
          if (seg == 0) {
            add(r, {i, 5 + i, kT});
          } else {
            add(r, {i, 5 + i, 10 + i, 15 + i});
          }
        }
      }
      if (seg == 0) {
        for (int j = 0; j < kKeepOutPoints; ++j, ++r) {
          add_range(r, 0, 10);
          add(r, {kT});
        }
      }
      if (seg == 1) {
        for (int j = 0; j < 2; ++j, ++r) add_range(r, 0, kNumVariables);
      }
      for (int j = 0; j < clearance_rows_; ++j, ++r) {
        add_range(r, 0, seg == 0 ? 10 : 20);
        add(r, {kT});
      }
    }
  }
  add_range(r, 10, 20);
  add(r, {kT});
  ++r;
  for (int i = 0; i < 5; ++i, ++r) add(r, {10 + i, 15 + i});
  return nz;
}

InterceptionPlan InterceptionNlp::ToPlan(const Eigen::VectorXd& x) const {
  InterceptionPlan plan;
  plan.t0_s = t0_;
  plan.face_index = face_;
  plan.approach = {q0_, qd0_, x.segment<5>(0), x.segment<5>(5), x[kT]};
  plan.descent = {x.segment<5>(0), x.segment<5>(5), x.segment<5>(10), x.segment<5>(15),
                  options_.descent_duration_s};
  plan.co_move_duration_s = options_.co_move_duration_s;
  return plan;
}

double InterceptionNlp::KeepOutRow(const Eigen::Vector3d& p,
                                   const Eigen::Matrix<double, 3, kNumVariables>* dp_dx,
                                   Eigen::Matrix<double, 1, kNumVariables>* row) const {
  // g = z + k max(0, u)^2, u = |p_xy - c|^2 - R^2, k such that g - z reaches
  // keep_out_z at falloff beyond R: the bound keep_out_z holds over the
  // disc and falls to the ground within the falloff (C1 at the rim).
  const double R = options_.keep_out_radius_m, F = options_.keep_out_falloff_m;
  const double u_f = (R + F) * (R + F) - R * R;
  const double k = options_.keep_out_z_m / (u_f * u_f);
  const Eigen::Vector2d d = p.head<2>() - options_.keep_out_center_m;
  const double u = std::max(0.0, d.squaredNorm() - R * R);
  if (row != nullptr) {
    *row = dp_dx->row(2) + (2.0 * k * u * 2.0) * (d.transpose() * dp_dx->topRows<2>());
  }
  return p.z() + k * u * u;
}

std::vector<RowKey> InterceptionNlp::RowKeys() const {
  std::vector<RowKey> keys;
  for (int j = 0; j < 20; ++j) keys.emplace_back(0, 0.0, j);
  for (const double sk : grid_.segments[0]) {
    for (int j = 0; j < 15 + kKeepOutPoints + clearance_rows_; ++j) keys.emplace_back(1, sk, j);
  }
  for (const double sk : grid_.segments[1]) {
    for (int j = 0; j < 17 + clearance_rows_; ++j) keys.emplace_back(2, sk, j);
  }
  for (int j = 0; j < 6; ++j) keys.emplace_back(3, 0.0, j);
  return keys;
}

SampleGrid InterceptionNlp::Violations(const Eigen::VectorXd& x) const {
  const InterceptionPlan plan = ToPlan(x);
  // Half the NLP's tightening: the grid enforces the margin, the check
  // accepts half of it, so a point enters the grid only if it uses more.
  const SampledLimits limits(model_, options_.trajectory, 0.5);
  const SampledLimits approach_limits = limits.Including(q0_, qd0_);
  const double t_a = t0_ + x[kT];
  const int K = options_.trajectory.check_samples_per_segment;
  SampleGrid out;
  out.segments.resize(2);
  for (int seg = 0; seg < 2; ++seg) {
    const QuinticSegment& s = seg == 0 ? plan.approach : plan.descent;
    const std::vector<double>& grid = grid_.segments[std::size_t(seg)];
    for (int k = 1; k < K; ++k) {
      const double sk = double(k) / K;
      if (InGrid(grid, sk)) continue;
      const SegmentPoint p = s.At(sk);
      bool bad = !(seg == 0 ? approach_limits : limits).Hold(p);
      if (!bad && seg == 0) {
        const Kinematics kin(model_, p.q.value);
        bad = std::min({KeepOutRow(kin.p_E, nullptr, nullptr), KeepOutRow(kin.o4, nullptr, nullptr),
                        KeepOutRow(kin.frames.X_BF[2].translation(), nullptr, nullptr)}) <
              options_.keep_out_z_m - 0.001;
      }
      if (!bad && seg == 1) {
        const Kinematics kin(model_, p.q.value);
        const Eigen::Vector3d e = kin.p_E - block_.Position(t_a + sk * options_.descent_duration_s);
        bad = !CorridorHolds(e, options_.corridor_radius_m);
      }
      if (!bad && other_arm_) {
        const double t = seg == 0 ? t0_ + sk * x[kT] : t_a + sk * options_.descent_duration_s;
        bad = !OccupancyHolds(Kinematics(model_, p.q.value), pad_x_m_, t, *other_arm_,
                              0.5 * clearance_bound_m_);
      }
      if (bad) out.segments[std::size_t(seg)].push_back(sk);
    }
  }
  return out;
}

namespace {

// Joint velocities that move the gripper with the block: J_v qd = v, no
// tilting (omega . n = 0), turning at the yaw rate.
JointVector MatchingVelocity(const LynxModel& model, const JointVector& q, const Eigen::Vector3d& v,
                             double yaw_rate) {
  const LynxJacobian J = GeometricJacobian(model, q);
  const Eigen::Vector3d n = ForwardKinematicsAllFrames(model, q).X_BF[1].linear().col(2);
  Eigen::Matrix<double, 5, 5> A;
  A.topRows<3>() = J.topRows<3>();
  A.row(3) = n.transpose() * J.bottomRows<3>();
  A.row(4) = Eigen::Vector3d::UnitZ().transpose() * J.bottomRows<3>();
  Eigen::Matrix<double, 5, 1> b;
  b << v, 0.0, yaw_rate;
  return A.colPivHouseholderQr().solve(b);
}

Eigen::Isometry3d TopPose(const Eigen::Vector3d& p, double yaw) {
  return MakePose(TopGraspRotation(yaw), p);
}

}  // namespace

namespace {

// A starting point at approach duration T: the best face's x (nearest q0),
// or false if no face has one.
struct GuessAt {
  double T;
  int face;
  Eigen::VectorXd x;
};

}  // namespace

// Tries approach durations in turn: at each, the top grasps of the block's
// predicted poses at t_a (raised) and t_g, face by face, nearest to q0.
// With another arm, on a finer grid of durations, only faces whose grasp
// window (the approach point, the grasp, the co-moving end and the lift's
// end, each at its time) keeps the own arm's radii from its occupancy.
bool ColdStartGuess(const LynxModel& model, const InterceptionOptions& options,
                    const JointVector& q0, double t0, const BlockMotion& block,
                    const std::vector<const BlockMotion*>& others, Eigen::VectorXd* x0, int* face,
                    int skip, unsigned face_mask, const ArmOccupancy* other_arm,
                    bool* blocked_by_other_arm, const JointVector& qd0) {
  if (blocked_by_other_arm) *blocked_by_other_arm = false;
  x0->resize(kNumVariables);  // (a no-op when the caller sized it)
  IkOptions ik;
  ik.q_reference = q0;
  const JointVector vmax = model.velocity_limits();
  const bool screen = other_arm != nullptr && !other_arm->empty();
  // Whether the grasp window of x keeps the radii from the other arm.
  const auto window_clear = [&](const Eigen::VectorXd& x, const Eigen::Isometry3d& X_grasp) {
    if (!screen) return true;
    const double ta = t0 + x[kT], tg = ta + options.descent_duration_s;
    const double tc = tg + options.co_move_duration_s;
    // The clearance the NLP's rows keep (its samples there at least).
    const double g = options.approach_gripper_mm, c = options.trajectory.other_arm_clearance_m;
    const JointVector qc = x.segment<5>(10) + options.co_move_duration_s * x.segment<5>(15);
    if (ArmClearanceM(model, *other_arm, x.segment<5>(0), ta, g) < c ||
        ArmClearanceM(model, *other_arm, x.segment<5>(10), tg, g) < c ||
        ArmClearanceM(model, *other_arm, qc, tc, g) < c) {
      return false;
    }
    // The lift: 5 cm up from where the co-moving ends, 0.3 s later.
    Eigen::Isometry3d X_up = X_grasp;
    X_up.translation() = EndEffectorPose(model, qc).translation() + Eigen::Vector3d(0, 0, 0.05);
    IkOptions up_ik;
    up_ik.q_reference = qc;
    const IkResult up = SolveIk(model, X_up, up_ik);
    return !up.exact() || ArmClearanceM(model, *other_arm, up.solutions.front(), tc + 0.3, g) >= c;
  };
  const auto best_at = [&](double T, GuessAt* out) {
    const double ta = t0 + T, tg = ta + options.descent_duration_s;
    double best = std::numeric_limits<double>::infinity();
    Eigen::VectorXd x(kNumVariables);
    for (int k = 0; k < 4; ++k) {
      if ((face_mask & (1u << k)) == 0) continue;
      // The open fingers must come down clear of the neighbours.
      if (ClearanceToOthers(model.gripper, model.gripper.HalfOpeningM(options.approach_gripper_mm),
                            block.Position(tg), block.Yaw(tg) + k * M_PI / 2, others,
                            tg) < kFingerClearanceMarginM) {
        continue;
      }
      const Eigen::Vector3d pa =
          block.Position(ta) + options.approach_height_m * Eigen::Vector3d::UnitZ();
      const Eigen::Isometry3d X_grasp = TopPose(block.Position(tg), block.Yaw(tg) + k * M_PI / 2);
      const IkResult a = SolveIk(model, TopPose(pa, block.Yaw(ta) + k * M_PI / 2), ik);
      const IkResult g = SolveIk(model, X_grasp, ik);
      if (!a.exact() || !g.exact()) continue;
      const JointVector qa = a.solutions.front(), qg = g.solutions.front();
      // Plausible within T at 70 % of the velocity limits.
      if (((qa - q0).cwiseAbs().cwiseQuotient(vmax)).maxCoeff() > 0.7 * T) continue;
      const double cost = (qa - q0).norm();
      if (cost >= best) continue;
      x.segment<5>(0) = qa;
      x.segment<5>(5) = MatchingVelocity(model, qa, block.Velocity(ta), block.YawRate(ta));
      x.segment<5>(10) = qg;
      x.segment<5>(15) = MatchingVelocity(model, qg, block.Velocity(tg), block.YawRate(tg));
      x[kT] = T;
      if (!window_clear(x, X_grasp)) {
        if (blocked_by_other_arm) *blocked_by_other_arm = true;
        continue;
      }
      best = cost;
      *out = {T, k, x};
    }
    return std::isfinite(best);
  };
  // Without another arm: the durations below, the first with a guess (or
  // the one after `skip` such).
  if (!screen) {
    for (const double T : {0.5, 0.7, 0.9, 1.2, 1.5, 2.0, 2.5}) {
      if (T < options.min_approach_duration_s || T > options.max_approach_duration_s) continue;
      GuessAt guess;
      if (!best_at(T, &guess) || skip-- > 0) continue;
      *x0 = guess.x;
      *face = guess.face;
      return true;
    }
    return false;
  }
  // With one: every 0.1 s; those whose whole guessed trajectory (at 20 ms)
  // also keeps clear first, then the others (Ipopt may bend the approach
  // round the other arm); a retry's start at least 0.3 s from the ones
  // tried before it.
  std::vector<GuessAt> clear_path, rest;
  for (double T = 0.5; T <= 2.5 + 1e-9; T += 0.1) {
    if (T < options.min_approach_duration_s || T > options.max_approach_duration_s) continue;
    GuessAt guess;
    if (!best_at(T, &guess)) continue;
    InterceptionPlan plan;
    plan.t0_s = t0;
    plan.approach = {q0, qd0, guess.x.segment<5>(0), guess.x.segment<5>(5), T};
    plan.descent = {guess.x.segment<5>(0), guess.x.segment<5>(5), guess.x.segment<5>(10),
                    guess.x.segment<5>(15), options.descent_duration_s};
    plan.co_move_duration_s = options.co_move_duration_s;
    bool path_clear = true;
    for (double t = t0; t <= plan.t_approach_s() && path_clear; t += 0.02) {
      JointVector q, qd;
      plan.Sample(t, &q, &qd);
      path_clear = ArmClearanceM(model, *other_arm, q, t, options.approach_gripper_mm) >= 0.0;
    }
    (path_clear ? clear_path : rest).push_back(guess);
  }
  clear_path.insert(clear_path.end(), rest.begin(), rest.end());
  std::vector<double> tried;
  for (const GuessAt& g : clear_path) {
    if (std::any_of(tried.begin(), tried.end(),
                    [&g](double T) { return std::abs(T - g.T) < 0.3 - 1e-9; })) {
      continue;
    }
    tried.push_back(g.T);
    if (skip-- > 0) continue;
    *x0 = g.x;
    *face = g.face;
    return true;
  }
  return false;
}

}  // namespace lynxstack::ocp::internal
