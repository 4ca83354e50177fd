#pragma once

// The set-points the course's ArmController sent its arm's PID controllers,
// tick by tick, for its three ways of commanding (al5d_gazebo's
// arm_controller.py, docs/COURSE.md):
//   command(q6)  the set-points themselves from the next period on;
//   set_pos(q6)  clamped to the limits, then way-points from the measured
//                configuration, np.linspace(0, 1, max(ceil(80 max|dq|), 2))
//                of the way, one a tick; the gripper jumps to its target;
//   set_vel(qd6) the set-points integrated at the velocities, one 50 Hz
//                period a tick, kept 0.1 inside the limits.
// A new call replaces whatever the previous one was still doing. Vectors are
// the course's: q1..q5 (rad, rad/s) and the gripper g (mm, mm/s).

#include <array>
#include <string>
#include <vector>

#include "lynxstack/core/arm_io.h"
#include "lynxstack/core/lynx_model.h"

namespace lynxstack {

using CourseVector = std::array<double, 6>;  // q1..q5 (rad), gripper (mm)

// set_pos's way-points from `start` to `goal` (already within the limits):
// both ends included, at least two.
std::vector<JointCommand> CourseWaypoints(const JointVector& start, const JointVector& goal,
                                          double gripper_mm);

class CourseSetpoints {
 public:
  explicit CourseSetpoints(const LynxModel& model, double period_s = kControlPeriodS);

  // Each returns the warnings the course printed (one per clamped joint).
  // The vectors must be finite (the caller checks: a non-finite command is
  // the command guard's to hold).
  void Command(const CourseVector& q6);
  std::vector<std::string> SetPos(const CourseVector& q6, const ArmState& measured);
  void SetVel(const CourseVector& qd6);
  // Keep the set-point in effect (a controller that stopped or died).
  void Hold();

  // The set-point for the coming period; advances an interpolation or an
  // integration by one tick.
  JointCommand Next();

 private:
  enum class Mode { kHold, kWaypoints, kVelocity };
  LynxModel model_;
  double period_s_;
  Mode mode_ = Mode::kHold;
  JointCommand current_;  // before any command: the course's start, q = 0, open
  std::vector<JointCommand> waypoints_;
  std::size_t next_waypoint_ = 0;
  CourseVector velocity_{};
};

}  // namespace lynxstack
