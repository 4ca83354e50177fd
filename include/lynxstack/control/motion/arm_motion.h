#pragma once

// One arm's motion as a policy drives it: the joint path it follows, the
// gripper command, and the servo that turns both into the course's PID
// set-points each control tick. New moves start from the reference (the
// path's desired state now), not from the measurement, so the reference
// stays smooth when a skill changes its mind.

#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "lynxstack/control/motion/clearance.h"
#include "lynxstack/control/motion/joint_path.h"
#include "lynxstack/control/motion/servo.h"
#include "lynxstack/core/arm_io.h"
#include "lynxstack/core/lynx_model.h"

namespace lynxstack::control {

struct MotionLimits {
  // Per joint (rad/s^2); the ocp planners' defaults, at which the course's gripper
  // holds a block (tests/sim).
  JointVector acceleration_rad_per_s2 = (JointVector() << 20, 20, 30, 50, 50).finished();
  double velocity_fraction = 0.9;  // of each joint's velocity limit
  double min_duration_s = 0.1;
};

// MoveLine's knots: n + 1 configurations from q0 (the first) along the
// straight line to X_BE_end, each by IK nearest the one before; false if a
// knot has no solution within max_orientation_error_rad.
bool StraightLineKnots(const LynxModel& model, const JointVector& q0,
                       const Eigen::Isometry3d& X_BE_end, int n, double max_orientation_error_rad,
                       std::vector<JointVector>* knots);

class ArmMotion {
 public:
  explicit ArmMotion(const LynxModel& model, const ServoOptions& servo = {});

  // Holds the measured configuration from t on, with the servo started as
  // if the PID's set-point in effect were q_ref_in_effect.
  void Reset(double t_s, const JointVector& q_measured, const JointVector& q_ref_in_effect);

  // The desired state at t.
  void Reference(double t_s, JointVector* q, JointVector* qd) const;
  JointVector ReferenceQ(double t_s) const;
  // The path being followed and when it ends.
  const JointPath& path() const { return path_; }
  double t_end_s() const { return path_.t_end_s(); }
  bool Done(double t_s) const { return t_s >= path_.t_end_s(); }

  void Follow(const JointPath& path) { path_ = path; }
  // A quintic from the reference at t to q1, at rest, as fast as `limits`
  // allow (with the start's speed taken into account). Returns the end time.
  double MoveTo(double t_s, const JointVector& q1, const MotionLimits& limits = {});
  // MoveTo if that path keeps `margin` above every column; else via the
  // start and the target raised straight up to `margin` above the highest
  // column they pass (the orientations kept). The end time, or a negative
  // number (nothing changed) if neither is clear.
  double MoveClear(double t_s, const JointVector& q1, const std::vector<Column>& columns,
                   double margin_m, const MotionLimits& limits = {},
                   const Eigen::Isometry3d* X_EC_held = nullptr);
  // The gripper from the reference's pose at t along a straight line to
  // X_BE_end (positions blended by a quintic time scaling, orientation
  // slerped), by inverse kinematics nearest the previous sample every
  // knot_dt_s. A knot's orientation may be the nearest one the arm reaches
  // (IK's projection: the slerp between two reachable orientations need not
  // be reachable, e.g. for the stacking grip, whose z_E must point at the
  // gripper from the base axis) when that is within max_orientation_error_rad.
  // False, changing nothing, if a knot has no such solution.
  bool MoveLine(double t_s, const Eigen::Isometry3d& X_BE_end, double duration_s,
                double knot_dt_s = 0.04, double max_orientation_error_rad = 0.02);

  void set_gripper_mm(double g) { gripper_mm_ = g; }
  double gripper_mm() const { return gripper_mm_; }

  // The command for the control period starting at o.t_s: the servo's
  // set-point for the reference in the middle of the period.
  JointCommand Command(const Observation& o);

  const LynxModel& model() const { return model_; }
  const JointServo& servo() const { return servo_; }

 private:
  LynxModel model_;
  JointServo servo_;
  JointPath path_;
  double gripper_mm_ = 30.0;
  double last_t_s_ = 0.0;
  bool started_ = false;
};

}  // namespace lynxstack::control
