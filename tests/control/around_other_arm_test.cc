// A skill's closed-form move planned again round the other arm's forecast
// (around_other_arm.h): a carry from over the turntable to over the goal,
// and a bar of the other arm's across it.

#include "lynxstack/control/skills/around_other_arm.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include "lynxstack/core/course_world.h"
#include "lynxstack/core/cube_grasps.h"
#include "lynxstack/core/forward_kinematics.h"
#include "lynxstack/core/geometry.h"
#include "lynxstack/core/inverse_kinematics.h"

namespace lynxstack::control {
namespace {

// Gripper down over p (base frame), its fingers turned to yaw, and the
// arm there (planning_examples.h's, which the ocp tests share).
Eigen::Isometry3d Down(const Eigen::Vector3d& p, double yaw) {
  return MakePose(TopGraspRotation(yaw), p);
}
JointVector At(const Eigen::Isometry3d& X) {
  const IkResult ik = SolveIk(LynxModel::Al5d(), X);
  EXPECT_TRUE(ik.exact());
  return ik.exact() ? ik.solutions.front() : JointVector::Zero();
}

struct Carry {
  LynxModel model = LynxModel::Al5d();
  JointVector q_from = JointVector::Zero(), q_to = JointVector::Zero();
  Eigen::Isometry3d X_to = Eigen::Isometry3d::Identity();
  ArmMotion arm{model};
  double t_end_s = 0.0;

  // From over the turntable's near side, 5 cm above its blocks' tops, to
  // the goal plate (planning_examples.h's course moves, red's base frame).
  Carry() {
    q_from = At(Down(Eigen::Vector3d(0.2, 0.1, 0.12), 0.0));
    const Eigen::Vector3d goal_B =
        X_WBase(Team::kRed).inverse() * FindPlatform(PlatformKind::kGoal, Team::kRed).top_center_W;
    X_to = Down(goal_B + Eigen::Vector3d(0, 0, 0.5 * course::kBlockEdgeM), 0.2);
    q_to = At(X_to);
    arm.Reset(0.0, q_from, q_from);
    t_end_s = arm.MoveTo(0.0, q_to);
  }
  Eigen::Vector3d GripperAt(double t_s) const {
    return EndEffectorPose(model, arm.ReferenceQ(t_s)).translation();
  }
};

// The other arm as bars 6 cm long and 1.5 cm thick, each across a path at
// a point it passes (p, heading along), for every step until t_leave; then
// 1 m above (gone). Steps of 0.1 s over 3 s.
struct Crossing {
  Eigen::Vector3d p, along;
};
ocp::ArmOccupancy BarsAcross(const std::vector<Crossing>& crossings, double t_leave) {
  std::vector<std::vector<ocp::Capsule>> steps;
  for (int k = 0; k <= 30; ++k) {
    const Eigen::Vector3d up(0, 0, 0.1 * k > t_leave ? 1.0 : 0.0);
    std::vector<ocp::Capsule> bars;
    for (const Crossing& c : crossings) {
      const Eigen::Vector3d across = c.along.cross(Eigen::Vector3d::UnitZ()).normalized();
      bars.push_back({c.p - 0.03 * across + up, c.p + 0.03 * across + up, 0.015});
    }
    steps.push_back(bars);
  }
  return ocp::ArmOccupancy(0.0, 0.1, std::move(steps));
}
Crossing CrossingOf(const std::function<Eigen::Vector3d(double)>& gripper_at, double t) {
  return {gripper_at(t), (gripper_at(t + 0.02) - gripper_at(t - 0.02)).normalized()};
}
ocp::ArmOccupancy BarAcross(const Carry& c, double t_cross, double t_leave) {
  return BarsAcross({CrossingOf([&c](double t) { return c.GripperAt(t); }, t_cross)}, t_leave);
}

// The least distance at 1 ms between the own arm on its path and the
// occupancy.
double LeastClearanceM(const Carry& c, const ocp::ArmOccupancy& occ, double t_end_s) {
  double least = 1e9;
  for (double t = 0.0; t <= t_end_s; t += 0.001) {
    least = std::min(least,
                     ocp::ArmClearanceM(c.model, occ, c.arm.ReferenceQ(t), t, c.arm.gripper_mm()));
  }
  return least;
}

TEST(AroundOtherArm, AClearMoveIsLeftAsItIs) {
  Carry c;
  ocp::PointToPointPlanner planner(c.model);
  // The bar 1 m above the path the whole time.
  const ocp::ArmOccupancy occ = BarAcross(c, 0.5 * c.t_end_s, -1.0);
  EXPECT_FALSE(std::isfinite(MoveMeetsOtherArmS(c.arm, &occ, 0.0)));
  AroundOtherArm around;
  around.planner = &planner;
  around.occupancy = &occ;
  EXPECT_EQ(GoRoundOtherArm(c.arm, 0.0, c.X_to, around), c.t_end_s);
  EXPECT_EQ(c.arm.t_end_s(), c.t_end_s);
}

TEST(AroundOtherArm, AMoveThatMeetsTheForecastIsPlannedRoundItAndEndsAtItsTarget) {
  Carry c;
  const double t_cross = 0.5 * c.t_end_s;
  // Bars across the path, until a second after the closed form would pass,
  // and across the point-to-point planner's own first guess (its closed
  // form: up, across, down) at its transfer's middle: Ipopt goes round
  // them or waits for them.
  ocp::PointToPointPlanner free_planner(c.model);
  const ocp::PointToPointResult free =
      free_planner.Plan(c.q_from, JointVector::Zero(), 0.0, c.X_to);
  ASSERT_TRUE(free.ok() && free.closed_form) << free.BriefReport();
  const auto free_gripper_at = [&](double t) -> Eigen::Vector3d {
    JointVector q, qd;
    free.plan.Sample(t, &q, &qd);
    return EndEffectorPose(c.model, q).translation();
  };
  const double t_free = 0.5 * (free.plan.t_lift_s() + free.plan.t_hover_s());
  const ocp::ArmOccupancy occ =
      BarsAcross({CrossingOf([&c](double t) { return c.GripperAt(t); }, t_cross),
                  CrossingOf(free_gripper_at, t_free)},
                 std::max(t_cross, t_free) + 1.0);
  const double t_meet = MoveMeetsOtherArmS(c.arm, &occ, 0.0);
  ASSERT_TRUE(std::isfinite(t_meet));
  EXPECT_LT(t_meet, t_cross);
  EXPECT_LT(LeastClearanceM(c, occ, c.t_end_s), -0.01);

  // Without a planner nothing changes.
  AroundOtherArm none;
  none.occupancy = &occ;
  EXPECT_EQ(GoRoundOtherArm(c.arm, 0.0, c.X_to, none), c.t_end_s);

  ocp::PointToPointPlanner planner(c.model);
  AroundOtherArm around;
  around.planner = &planner;
  around.occupancy = &occ;
  const double t_end = GoRoundOtherArm(c.arm, 0.0, c.X_to, around);
  const ocp::PointToPointResult r = planner.Plan(c.q_from, JointVector::Zero(), 0.0, c.X_to, &occ);
  ASSERT_TRUE(r.ok()) << r.BriefReport();
  EXPECT_FALSE(r.closed_form);
  EXPECT_EQ(c.arm.t_end_s(), t_end);
  EXPECT_NE(t_end, c.t_end_s);
  EXPECT_FALSE(std::isfinite(MoveMeetsOtherArmS(c.arm, &occ, 0.0)));
  // Clear at 1 ms (ArmClearanceM's points; the planner checks them every
  // 5 ms), and at rest at the target: the same gripper pose within a
  // millimetre and a milliradian.
  EXPECT_GE(LeastClearanceM(c, occ, t_end), 0.0);
  const Eigen::Isometry3d X_end = EndEffectorPose(c.model, c.arm.ReferenceQ(t_end + 0.1));
  EXPECT_LT((X_end.translation() - c.X_to.translation()).norm(), 1e-3);
  EXPECT_LT(Eigen::AngleAxisd(X_end.linear().transpose() * c.X_to.linear()).angle(), 1e-3);
}

TEST(AroundOtherArm, WithNoClearPlanTheClosedFormStays) {
  Carry c;
  ocp::PointToPointPlanner planner(c.model);
  // The bar over the target the whole horizon: every move there meets it.
  std::vector<std::vector<ocp::Capsule>> steps(
      31, {ocp::Capsule{c.X_to.translation() - Eigen::Vector3d(0.05, 0, 0),
                        c.X_to.translation() + Eigen::Vector3d(0.05, 0, 0), 0.03}});
  const ocp::ArmOccupancy occ(0.0, 0.1, std::move(steps));
  ASSERT_TRUE(std::isfinite(MoveMeetsOtherArmS(c.arm, &occ, 0.0)));
  AroundOtherArm around;
  around.planner = &planner;
  around.occupancy = &occ;
  EXPECT_EQ(GoRoundOtherArm(c.arm, 0.0, c.X_to, around), c.t_end_s);
  EXPECT_EQ(c.arm.t_end_s(), c.t_end_s);
  EXPECT_EQ(c.arm.ReferenceQ(0.5 * c.t_end_s), [&] {
    ArmMotion fresh(c.model);
    fresh.Reset(0.0, c.q_from, c.q_from);
    fresh.MoveTo(0.0, c.q_to);
    return fresh.ReferenceQ(0.5 * c.t_end_s);
  }());
}

// The columns a skill keeps clear of decide too: the same move and bars
// that are planned round above, with a column 1 m tall round the path's
// middle (every path from the start to the target passes through it), keep
// the closed form; without the column they are planned round.
TEST(AroundOtherArm, APlanThroughAColumnIsNotTaken) {
  for (const bool column : {true, false}) {
    SCOPED_TRACE(column ? "with the column" : "without");
    Carry c;
    const double t_cross = 0.5 * c.t_end_s;
    const ocp::ArmOccupancy occ = BarAcross(c, t_cross, t_cross + 1.0);
    ASSERT_TRUE(std::isfinite(MoveMeetsOtherArmS(c.arm, &occ, 0.0)));
    ocp::PointToPointPlanner planner(c.model);
    ASSERT_TRUE(planner.Plan(c.q_from, JointVector::Zero(), 0.0, c.X_to, &occ).ok());
    AroundOtherArm around;
    around.planner = &planner;
    around.occupancy = &occ;
    if (column) around.columns = {Column{c.GripperAt(t_cross).head<2>(), 0.08, 1.0}};
    const double t_end = GoRoundOtherArm(c.arm, 0.0, c.X_to, around);
    if (column) {
      EXPECT_EQ(t_end, c.t_end_s);
    } else {
      EXPECT_NE(t_end, c.t_end_s);
    }
  }
}

}  // namespace
}  // namespace lynxstack::control
