#include "lynxstack/core/course_setpoints.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace lynxstack {
namespace {

// The course kept set_vel's integration this far inside each limit.
constexpr double kVelocityMargin = 0.1;

std::string ClampWarning(const char* what, int index, double value, double limit) {
  char line[160];
  std::snprintf(line, sizeof line, "set_pos: %s %d is %.4g, beyond its limit %.4g: clamped", what,
                index, value, limit);
  return line;
}

}  // namespace

std::vector<JointCommand> CourseWaypoints(const JointVector& start, const JointVector& goal,
                                          double gripper_mm) {
  const double distance = (goal - start).cwiseAbs().maxCoeff();
  // np.linspace(0, 1, max(ceil(80 * dist), 2)): way-points include both ends.
  const int n = std::max(int(std::ceil(80.0 * distance)), 2);
  std::vector<JointCommand> w;
  w.reserve(std::size_t(n));
  for (int k = 0; k < n; ++k) {
    JointCommand c;
    c.q_ref = start + (goal - start) * (double(k) / double(n - 1));
    c.gripper_mm = gripper_mm;  // the gripper is not interpolated
    w.push_back(c);
  }
  return w;
}

CourseSetpoints::CourseSetpoints(const LynxModel& model, double period_s)
    : model_(model), period_s_(period_s) {}

void CourseSetpoints::Command(const CourseVector& q6) {
  for (int i = 0; i < kNumArmJoints; ++i) current_.q_ref[i] = q6[std::size_t(i)];
  current_.qd_ref.setZero();
  current_.gripper_mm = q6[5];
  mode_ = Mode::kHold;
}

std::vector<std::string> CourseSetpoints::SetPos(const CourseVector& q6, const ArmState& measured) {
  std::vector<std::string> warnings;
  const JointVector lo = model_.lower_limits(), hi = model_.upper_limits();
  JointVector goal;
  for (int i = 0; i < kNumArmJoints; ++i) {
    const double q = q6[std::size_t(i)];
    goal[i] = std::clamp(q, lo[i], hi[i]);
    if (q != goal[i])
      warnings.push_back(ClampWarning("joint", i + 1, q, q < lo[i] ? lo[i] : hi[i]));
  }
  const GripperModel& g = model_.gripper;
  const double gripper_mm = std::clamp(q6[5], g.command_min_mm, g.command_max_mm);
  if (gripper_mm != q6[5]) {
    warnings.push_back(ClampWarning(
        "joint", 6, q6[5], q6[5] < g.command_min_mm ? g.command_min_mm : g.command_max_mm));
  }
  // From the measured configuration, within the limits (a joint pushed a
  // little past one would make the first way-point one the guard holds).
  waypoints_ = CourseWaypoints(measured.q.cwiseMax(lo).cwiseMin(hi), goal, gripper_mm);
  next_waypoint_ = 0;
  mode_ = Mode::kWaypoints;
  return warnings;
}

void CourseSetpoints::SetVel(const CourseVector& qd6) {
  velocity_ = qd6;
  current_.qd_ref.setZero();
  mode_ = Mode::kVelocity;
}

void CourseSetpoints::Hold() { mode_ = Mode::kHold; }

JointCommand CourseSetpoints::Next() {
  switch (mode_) {
    case Mode::kHold:
      break;
    case Mode::kWaypoints:
      current_ = waypoints_[next_waypoint_];
      if (++next_waypoint_ == waypoints_.size()) mode_ = Mode::kHold;
      break;
    case Mode::kVelocity: {
      const JointVector lo = model_.lower_limits(), hi = model_.upper_limits();
      for (int i = 0; i < kNumArmJoints; ++i) {
        current_.q_ref[i] = std::clamp(current_.q_ref[i] + velocity_[std::size_t(i)] * period_s_,
                                       lo[i] + kVelocityMargin, hi[i] - kVelocityMargin);
      }
      const GripperModel& g = model_.gripper;
      current_.gripper_mm =
          std::clamp(current_.gripper_mm + velocity_[5] * period_s_,
                     g.command_min_mm + kVelocityMargin, g.command_max_mm - kVelocityMargin);
      break;
    }
  }
  return current_;
}

}  // namespace lynxstack
