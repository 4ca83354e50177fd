#include "lynxstack/control/motion/arm_motion.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "lynxstack/core/forward_kinematics.h"
#include "lynxstack/core/inverse_kinematics.h"

namespace lynxstack::control {

ArmMotion::ArmMotion(const LynxModel& model, const ServoOptions& servo)
    : model_(model), servo_(model, servo) {}

void ArmMotion::Reset(double t_s, const JointVector& q_measured,
                      const JointVector& q_ref_in_effect) {
  path_ = JointPath::Hold(t_s, q_measured);
  servo_.Reset(q_ref_in_effect, q_measured);
  last_t_s_ = t_s;
  started_ = true;
}

void ArmMotion::Reference(double t_s, JointVector* q, JointVector* qd) const {
  path_.Sample(t_s, q, qd);
}

JointVector ArmMotion::ReferenceQ(double t_s) const {
  JointVector q, qd;
  path_.Sample(t_s, &q, &qd);
  return q;
}

double ArmMotion::MoveTo(double t_s, const JointVector& q1, const MotionLimits& limits) {
  JointVector q0, qd0;
  path_.Sample(t_s, &q0, &qd0);
  double T =
      RestToRestDuration(model_, q0, q1, limits.acceleration_rad_per_s2, limits.velocity_fraction);
  // A start in motion: enough time to turn the start velocity around at the
  // acceleration limit.
  for (int i = 0; i < kNumArmJoints; ++i) {
    T = std::max(T, 1.5 * std::abs(qd0[i]) / limits.acceleration_rad_per_s2[i]);
  }
  T = std::max(T, limits.min_duration_s);
  JointPath p = JointPath::StartingAt(t_s, q0, qd0);
  p.Append(q1, JointVector::Zero(), T);
  path_ = p;
  return t_s + T;
}

namespace {

// q's gripper position with rotation R, raised until its lowest point is
// at z_safe, and by at least `rise` (an end already above the column it is
// near is then left, or reached, from above, not from the side); pulled
// towards the base when that is out of reach (the far edge of the
// workspace): by 0, then 3, then 6 cm.
bool Raised(const LynxModel& model, const JointVector& q, const Eigen::Matrix3d& R, double z_safe,
            double rise, const Eigen::Isometry3d* X_EC_held, JointVector* out) {
  const auto raised_at = [&](double pull) {
    Eigen::Isometry3d X = EndEffectorPose(model, q);
    X.linear() = R;
    const Eigen::Vector3d radial(X.translation().x(), X.translation().y(), 0.0);
    X.translation() -= pull * radial.normalized();
    double lowest0 = X.translation().z();
    for (const Eigen::Vector3d& p : GripperPoints(model, q, X_EC_held))
      lowest0 = std::min(lowest0, p.z());
    const double z_goal = std::max(z_safe, lowest0 + rise);
    IkOptions ik;
    ik.q_reference = q;
    for (int pass = 0; pass < 3; ++pass) {
      const IkResult r = SolveIk(model, X, ik);
      if (!r.exact()) return false;
      *out = r.solutions.front();
      double lowest = X.translation().z();
      for (const Eigen::Vector3d& p : GripperPoints(model, *out, X_EC_held))
        lowest = std::min(lowest, p.z());
      if (lowest >= z_goal - 1e-4) return true;
      X.translation().z() += z_goal - lowest;
    }
    return false;
  };
  for (const double pull : {0.0, 0.03, 0.06}) {
    if (raised_at(pull)) return true;
  }
  return false;
}

}  // namespace

double ArmMotion::MoveClear(double t_s, const JointVector& q1, const std::vector<Column>& columns,
                            double margin_m, const MotionLimits& limits,
                            const Eigen::Isometry3d* X_EC_held) {
  const JointPath before = path_;
  JointVector q0, qd0;
  before.Sample(t_s, &q0, &qd0);
  // A start already closer than the margin (just above the tower after a
  // release) only has to get no closer.
  const double start_clearance =
      PathClearance(model_, JointPath::Hold(t_s, q0), t_s, t_s, columns, X_EC_held);
  const double required = std::min(margin_m, start_clearance - 1e-3);
  const double t_end = MoveTo(t_s, q1, limits);
  if (PathClearance(model_, path_, t_s, t_end, columns, X_EC_held) >= required) return t_end;
  // Via the start and the target raised above the columns the direct move
  // would enter, each end above those nearer to it; higher if the move
  // between them still dips into one.
  const Eigen::Vector2d p_start = EndEffectorPose(model_, q0).translation().head<2>();
  const Eigen::Vector2d p_end = EndEffectorPose(model_, q1).translation().head<2>();
  double top_start = -1.0, top_end = -1.0;
  for (const Column& c : columns) {
    if (PathClearance(model_, path_, t_s, t_end, {c}, X_EC_held) >= required) continue;
    double& top = (c.center_B - p_start).norm() < (c.center_B - p_end).norm() ? top_start : top_end;
    top = std::max(top, c.top_z_m);
  }
  const Eigen::Matrix3d R0 = EndEffectorPose(model_, q0).linear();
  const Eigen::Matrix3d R1 = EndEffectorPose(model_, q1).linear();
  const auto leg = [&](const JointVector& from, const JointVector& to) {
    return std::max(limits.min_duration_s,
                    RestToRestDuration(model_, from, to, limits.acceleration_rad_per_s2,
                                       limits.velocity_fraction));
  };
  // Attempts: each end above its own columns, then both above everything
  // in the way; each first with the start's orientation at the raised
  // start, then turned to the target's up there (so the wrist does not
  // swing the fingers down beside the start's obstacle, a tower); all of it
  // first rising 3 cm at least, then 7, then 12 (a low start reaches the
  // height of a tower's top only near the end of the move).
  for (int attempt = 0; attempt < 12; ++attempt) {
    const bool both = attempt % 2 == 1;
    const double extra = margin_m + 0.01 * (1 + int(both));
    const Eigen::Matrix3d& Ra = attempt % 4 < 2 ? R0 : R1;
    const double rise = attempt < 4 ? 0.03 : attempt < 8 ? 0.07 : 0.12;
    const auto raised = [&](const JointVector& q, const Eigen::Matrix3d& R, double z_safe,
                            JointVector* out) {
      return Raised(model_, q, R, z_safe, rise, X_EC_held, out);
    };
    JointVector a = q0, b = q1;
    if (!both) {
      if (top_start >= 0.0 && !raised(q0, Ra, top_start + extra, &a)) continue;
      if (top_end >= 0.0 && !raised(q1, R1, top_end + extra, &b)) continue;
    } else {
      const double top = std::max(top_start, top_end) + extra;
      if (!raised(q0, Ra, top, &a) || !raised(q1, R1, top, &b)) continue;
    }
    path_ = before;
    MoveTo(t_s, a, limits);
    JointPath p = path_;
    // Through the via points without stopping: each via's velocity is the
    // mean of its two legs' mean velocities where they agree in sign.
    const double Tab = leg(a, b), Tb1 = leg(b, q1);
    JointVector vb = JointVector::Zero();
    for (int i = 0; i < kNumArmJoints; ++i) {
      const double u = (b[i] - a[i]) / Tab, w = (q1[i] - b[i]) / Tb1;
      if (u * w > 0) vb[i] = 0.5 * (u + w);
    }
    p.Append(b, vb, Tab);
    p.Append(q1, JointVector::Zero(), Tb1);
    path_ = p;
    if (PathClearance(model_, path_, t_s, path_.t_end_s(), columns, X_EC_held) >= required - 1e-3) {
      return path_.t_end_s();
    }
  }
  path_ = before;
  return -1.0;
}

bool StraightLineKnots(const LynxModel& model, const JointVector& q0,
                       const Eigen::Isometry3d& X_BE_end, int n, double max_orientation_error_rad,
                       std::vector<JointVector>* knots) {
  const Eigen::Isometry3d X0 = EndEffectorPose(model, q0);
  const Eigen::Quaterniond r0(X0.linear()), r1(X_BE_end.linear());
  knots->assign(1, q0);
  IkOptions ik;
  for (int k = 1; k <= n; ++k) {
    const double tau = double(k) / n;
    const double s = tau * tau * tau * (10.0 - 15.0 * tau + 6.0 * tau * tau);
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = r0.slerp(s, r1).toRotationMatrix();
    X.translation() = (1.0 - s) * X0.translation() + s * X_BE_end.translation();
    ik.q_reference = knots->back();
    const IkResult r = SolveIk(model, X, ik);
    if (!r.has_solution() || r.orientation_error_rad > max_orientation_error_rad) return false;
    knots->push_back(r.solutions.front());
  }
  return true;
}

bool ArmMotion::MoveLine(double t_s, const Eigen::Isometry3d& X_BE_end, double duration_s,
                         double knot_dt_s, double max_orientation_error_rad) {
  JointVector q0, qd0;
  path_.Sample(t_s, &q0, &qd0);
  const int n = std::max(1, int(std::ceil(duration_s / knot_dt_s)));
  std::vector<JointVector> knots;
  if (!StraightLineKnots(model_, q0, X_BE_end, n, max_orientation_error_rad, &knots)) return false;
  const double h = duration_s / n;
  JointPath p = JointPath::StartingAt(t_s, q0, qd0);
  for (int k = 1; k <= n; ++k) {
    const JointVector v =
        k == n ? JointVector::Zero() : JointVector((knots[k + 1] - knots[k - 1]) / (2 * h));
    p.Append(knots[k], v, h);
  }
  path_ = p;
  return true;
}

JointCommand ArmMotion::Command(const Observation& o) {
  if (!started_) Reset(o.t_s, o.own.q, o.own.q);
  const double dt = std::max(1e-3, o.t_s - last_t_s_);
  last_t_s_ = o.t_s;
  // The set-point is held over the coming period: aim at its middle.
  JointVector q, qd, qdd;
  path_.Sample(o.t_s + 0.5 * kControlPeriodS, &q, &qd, &qdd);
  JointCommand c;
  c.q_ref = servo_.SetPoint(q, qd, qdd, o.own.q, dt);
  c.gripper_mm = gripper_mm_;
  return c;
}

}  // namespace lynxstack::control
