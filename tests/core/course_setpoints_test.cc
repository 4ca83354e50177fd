// The course's set-point rules (sim/course_setpoints.h), tick by tick,
// against the course's Python: np.linspace way-points, the clamp, set_vel's
// integration 0.1 inside the limits, each call replacing the previous one.

#include "lynxstack/core/course_setpoints.h"

#include <gtest/gtest.h>

#include <cmath>

namespace lynxstack::sim {
namespace {

constexpr double kPeriodS = 0.02;

ArmState At(const JointVector& q) {
  ArmState s;
  s.q = q;
  return s;
}

TEST(CourseSetpoints, HoldsTheStartUntilCommanded) {
  CourseSetpoints s(LynxModel::Al5d(), kPeriodS);
  for (int k = 0; k < 3; ++k) {
    const JointCommand c = s.Next();
    EXPECT_EQ(c.q_ref, JointVector::Zero());
    EXPECT_EQ(c.gripper_mm, 30.0);
  }
}

TEST(CourseSetpoints, SetPosIsTheCoursesLinspaceFromTheMeasuredConfiguration) {
  CourseSetpoints s(LynxModel::Al5d(), kPeriodS);
  JointVector start, goal;
  start << 0.1, -0.2, 0.3, 0.0, 0.5;
  goal << 0.6, -0.2, 0.1, 0.0, 0.5;  // joint 1 moves most: 0.5 rad
  const std::vector<std::string> warnings =
      s.SetPos({goal[0], goal[1], goal[2], goal[3], goal[4], 10.0}, At(start));
  EXPECT_TRUE(warnings.empty());
  const int n = 40;  // max(ceil(80 * 0.5), 2)
  for (int k = 0; k < n; ++k) {
    const JointCommand c = s.Next();
    const JointVector expected = start + (goal - start) * (double(k) / (n - 1));
    EXPECT_LT((c.q_ref - expected).cwiseAbs().maxCoeff(), 1e-15) << "tick " << k;
    EXPECT_EQ(c.gripper_mm, 10.0) << "the gripper is not interpolated";
  }
  EXPECT_EQ(s.Next().q_ref, goal) << "then it holds the goal";
}

TEST(CourseSetpoints, ASmallMoveStillTakesTwoTicks) {
  CourseSetpoints s(LynxModel::Al5d(), kPeriodS);
  s.SetPos({0.001, 0, 0, 0, 0, 30}, At(JointVector::Zero()));
  EXPECT_EQ(s.Next().q_ref[0], 0.0);
  EXPECT_EQ(s.Next().q_ref[0], 0.001);
}

TEST(CourseSetpoints, SetPosClampsEachJointWithAWarning) {
  const LynxModel model = LynxModel::Al5d();
  CourseSetpoints s(model, kPeriodS);
  const std::vector<std::string> warnings =
      s.SetPos({2.0, 0.0, -3.0, 0.0, 0.0, 40.0}, At(JointVector::Zero()));
  ASSERT_EQ(warnings.size(), 3u);
  EXPECT_NE(warnings[0].find("joint 1"), std::string::npos);
  EXPECT_NE(warnings[1].find("joint 3"), std::string::npos);
  EXPECT_NE(warnings[2].find("joint 6"), std::string::npos);
  JointCommand last;
  for (int k = 0; k < 400; ++k) last = s.Next();
  EXPECT_EQ(last.q_ref[0], model.upper_limits()[0]);
  EXPECT_EQ(last.q_ref[2], model.lower_limits()[2]);
  EXPECT_EQ(last.gripper_mm, model.gripper.command_max_mm);
}

TEST(CourseSetpoints, CommandReplacesAnInterpolationAtOnce) {
  CourseSetpoints s(LynxModel::Al5d(), kPeriodS);
  s.SetPos({1.0, 0, 0, 0, 0, 30}, At(JointVector::Zero()));
  s.Next();
  s.Next();
  s.Command({-0.3, 0.2, 0.1, 0.0, 0.4, -5.0});
  const JointCommand c = s.Next();
  EXPECT_EQ(c.q_ref[0], -0.3);
  EXPECT_EQ(c.q_ref[4], 0.4);
  EXPECT_EQ(c.gripper_mm, -5.0);
  EXPECT_EQ(s.Next().q_ref[0], -0.3) << "and holds it";
}

TEST(CourseSetpoints, SetVelIntegratesAtFiftyHertzAndStopsPointOneInsideTheLimits) {
  const LynxModel model = LynxModel::Al5d();
  CourseSetpoints s(model, kPeriodS);
  s.SetVel({1.0, -0.5, 0.0, 0.0, 0.0, 10.0});
  const JointCommand c1 = s.Next();
  EXPECT_NEAR(c1.q_ref[0], 0.02, 1e-15);
  EXPECT_NEAR(c1.q_ref[1], -0.01, 1e-15);
  EXPECT_NEAR(c1.gripper_mm, 30.0 - 0.1, 1e-12) << "30 + 10 * 0.02, kept 0.1 inside 30";
  const JointCommand c2 = s.Next();
  EXPECT_NEAR(c2.q_ref[0], 0.04, 1e-15);
  JointCommand last;
  for (int k = 0; k < 1000; ++k) last = s.Next();
  EXPECT_NEAR(last.q_ref[0], model.upper_limits()[0] - 0.1, 1e-12);
  EXPECT_NEAR(last.q_ref[1], model.lower_limits()[1] + 0.1, 1e-12);
  EXPECT_NEAR(last.gripper_mm, model.gripper.command_max_mm - 0.1, 1e-12);
  s.SetVel({0.0, 0.0, 0.0, 0.0, 0.0, -10.0});
  EXPECT_NEAR(s.Next().gripper_mm, 29.9 - 0.2, 1e-12);
  for (int k = 0; k < 1000; ++k) last = s.Next();
  EXPECT_NEAR(last.gripper_mm, model.gripper.command_min_mm + 0.1, 1e-12);
}

TEST(CourseSetpoints, HoldFreezesWhereAnInterpolationWas) {
  CourseSetpoints s(LynxModel::Al5d(), kPeriodS);
  s.SetPos({1.0, 0, 0, 0, 0, 30}, At(JointVector::Zero()));
  s.Next();
  const JointCommand reached = s.Next();
  s.Hold();
  EXPECT_EQ(s.Next().q_ref, reached.q_ref);
  EXPECT_EQ(s.Next().q_ref, reached.q_ref);
}

TEST(CourseWaypoints, MatchCourseSimsInterpolation) {
  JointVector start = JointVector::Zero(), goal = JointVector::Zero();
  goal[3] = -0.7;
  const std::vector<JointCommand> w = CourseWaypoints(start, goal, 5.0);
  ASSERT_EQ(w.size(), 56u);  // ceil(80 * 0.7)
  EXPECT_EQ(w.front().q_ref, start);
  EXPECT_EQ(w.back().q_ref, goal);
}

}  // namespace
}  // namespace lynxstack::sim
