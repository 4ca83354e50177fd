#include "lynxstack/sim/arm_controller.h"

#include <cmath>

namespace lynxstack::sim {
namespace {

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

}  // namespace lynxstack::sim
