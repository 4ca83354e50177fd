#pragma once

// A joint-space path in time: consecutive quintic segments (ocp's
// QuinticSegment: positions and velocities given at both ends, zero end
// accelerations), held at rest at its last point after it ends. What a skill
// asks the servo to follow: the planners' plans become one, and so do the
// skills' own moves.

#include <vector>

#include "lynxstack/core/lynx_model.h"
#include "lynxstack/ocp/interception.h"
#include "lynxstack/ocp/point_to_point.h"
#include "lynxstack/ocp/quintic_segment.h"

namespace lynxstack::control {

class JointPath {
 public:
  JointPath() = default;
  // At rest at q from t on.
  static JointPath Hold(double t_s, const JointVector& q);
  // Starts at t at (q, qd): the first segment appended leaves with qd. Until
  // one is, the path holds q at rest.
  static JointPath StartingAt(double t_s, const JointVector& q, const JointVector& qd);
  static JointPath FromPlan(const ocp::InterceptionPlan& plan);
  static JointPath FromPlan(const ocp::PointToPointPlan& plan);

  // Appends a segment from the current end (position and velocity) to (q1, v1)
  // over duration_s > 0.
  void Append(const JointVector& q1, const JointVector& v1, double duration_s);

  bool empty() const { return segments_.empty() && !has_start_; }
  double t_start_s() const { return t_start_; }
  double t_end_s() const;
  JointVector end_q() const;
  JointVector end_qd() const;
  // Position and velocity at t: before the start, the start at rest; after
  // the end, the end position at rest (a path that ends moving, like a
  // co-moving grasp, must be followed by another before it ends).
  void Sample(double t_s, JointVector* q, JointVector* qd, JointVector* qdd = nullptr) const;

 private:
  double t_start_ = 0.0;
  bool has_start_ = false;
  JointVector q_start_ = JointVector::Zero();
  JointVector qd_start_ = JointVector::Zero();
  std::vector<ocp::QuinticSegment> segments_;
};

// The shortest duration (s) of a rest-to-rest quintic from q0 to q1 that
// keeps every joint within fraction * its velocity limit and within
// acceleration_limits (rad/s^2): a quintic's peak speed is 1.875 |dq| / T and
// its peak acceleration 5.774 |dq| / T^2.
double RestToRestDuration(const LynxModel& model, const JointVector& q0, const JointVector& q1,
                          const JointVector& acceleration_limits, double velocity_fraction);

}  // namespace lynxstack::control
