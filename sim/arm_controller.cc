#include "lynxstack/sim/arm_controller.h"

#include <cmath>

namespace lynxstack::sim {
namespace {

double Round3(double v) { return std::round(v * 1000.0) / 1000.0; }

JointCommand ToCommand(const CourseVector& q6) {
  JointCommand c;
  for (int i = 0; i < kNumArmJoints; ++i) c.q_ref[i] = q6[std::size_t(i)];
  c.gripper_mm = q6[5];
  return c;
}

}  // namespace

bool ArmController::command(const CourseVector& q6) {
  return sim_.SetCommand(team_, ToCommand(q6));
}

bool ArmController::set_pos(const CourseVector& q6) {
  const JointCommand c = ToCommand(q6);
  return sim_.SetPositionInterpolated(team_, c.q_ref, c.gripper_mm);
}

std::pair<CourseVector, CourseVector> CourseRounded(const ArmState& s) {
  CourseVector q{}, qd{};
  for (int i = 0; i < kNumArmJoints; ++i) {
    q[std::size_t(i)] = Round3(s.q[i]);
    qd[std::size_t(i)] = Round3(s.qd[i]);
  }
  q[5] = Round3(s.gripper_mm);
  qd[5] = Round3(s.gripper_rate_mm_per_s);
  return {q, qd};
}

std::pair<CourseVector, CourseVector> ArmController::get_state() const {
  return CourseRounded(sim_.TrueArmState(team_));
}

std::pair<CourseVector, CourseVector> ArmController::get_opponent_state() const {
  return CourseRounded(sim_.TrueArmState(team_ == Team::kRed ? Team::kBlue : Team::kRed));
}

CourseObjectState ArmController::get_object_state() {
  objects_.Update(sim_.Observe(team_).blocks);
  return objects_.State();
}

void CourseObjects::Update(const std::vector<BlockSample>& samples) {
  for (const BlockSample& s : samples) {
    auto [it, inserted] = seen_.try_emplace(s.name, Seen{s, s, false});
    if (!inserted) {
      it->second.previous = it->second.latest;
      it->second.latest = s;
      it->second.has_previous = true;
    }
  }
}

CourseObjectState CourseObjects::State() const {
  CourseObjectState out;
  for (const auto& [name, seen] : seen_) {
    Eigen::Matrix4d T = seen.latest.X_WB.matrix();
    T.topRightCorner<3, 1>() *= 1e3;
    Eigen::Matrix<double, 6, 1> twist = Eigen::Matrix<double, 6, 1>::Zero();
    const double dt = seen.latest.capture_time_s - seen.previous.capture_time_s;
    if (seen.has_previous && dt > 0.0) {
      twist.head<3>() = (seen.latest.X_WB.translation() - seen.previous.X_WB.translation()) / dt;
      const Eigen::AngleAxisd dR(seen.latest.X_WB.linear() *
                                 seen.previous.X_WB.linear().transpose());
      twist.tail<3>() = dR.axis() * dR.angle() / dt;
    }
    out.names.push_back(name);
    out.poses_mm.push_back(T);
    out.twists.push_back(twist);
  }
  return out;
}

}  // namespace lynxstack::sim
