// Another arm's forecast occupancy in the planners: the capsules' distance
// and the soft minimum against finite differences, the NLP's clearance rows
// exact, and a plan that keeps its clearance from a capsule crossing its
// path where the plan without it goes through.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

#include "interception_nlp.h"
#include "lynxstack/core/forward_kinematics.h"
#include "lynxstack/core/random_stream.h"
#include "lynxstack/ocp/arm_occupancy.h"
#include "lynxstack/ocp/interception.h"
#include "lynxstack/ocp/other_arm_benchmark.h"
#include "lynxstack/ocp/point_to_point.h"
#include "planning_examples.h"
#include "point_to_point_nlp.h"
#include "trajectory_checks.h"

namespace lynxstack::ocp {
namespace {

Eigen::Vector3d RandomVector(RandomStream& r, double half) {
  return Eigen::Vector3d(r.Uniform(-half, half), r.Uniform(-half, half), r.Uniform(-half, half));
}

// A capsule moving at constant rates over [0, 1] s: two steps.
ArmOccupancy Moving(const Capsule& c0, const Capsule& rate) {
  Capsule c1 = c0;
  c1.a += rate.a;
  c1.b += rate.b;
  c1.radius_m += rate.radius_m;
  return ArmOccupancy(0.0, 1.0, {{c0}, {c1}});
}

// d/dp and d/dt of the distance to a moving capsule against central
// differences (h = 1e-6 m or s) at 2000 seeded cases, points at least 1 mm
// off the axis (the distance is C1 there: its gradient, the unit vector
// from the nearest axis point, is continuous, the clamped ends included).
TEST(ArmOccupancy, CapsuleDistanceDerivativesMatchFiniteDifferences) {
  RandomStream r(31);
  int checked = 0;
  for (int n = 0; n < 2000; ++n) {
    Capsule c{RandomVector(r, 0.2), RandomVector(r, 0.2), r.Uniform(0.0, 0.05)};
    Capsule rate{RandomVector(r, 0.5), RandomVector(r, 0.5), r.Uniform(-0.01, 0.01)};
    const Eigen::Vector3d p = RandomVector(r, 0.3);
    const ArmOccupancy occ = Moving(c, rate);
    const double t = r.Uniform(0.1, 0.9);
    Capsule ct, rt;
    ct = occ.At(0, t, &rt);
    Eigen::Vector3d d_dp;
    double d_dt;
    const double d = CapsuleDistance(ct, rt, p, &d_dp, &d_dt);
    if (d + ct.radius_m < 1e-3) continue;
    const double h = 1e-6;
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector3d e = h * Eigen::Vector3d::Unit(i);
      const double fd = (CapsuleDistance(ct, rt, p + e) - CapsuleDistance(ct, rt, p - e)) / (2 * h);
      EXPECT_NEAR(d_dp[i], fd, 1e-5);
    }
    const double fd_t =
        (CapsuleDistance(occ.At(0, t + h), {}, p) - CapsuleDistance(occ.At(0, t - h), {}, p)) /
        (2 * h);
    EXPECT_NEAR(d_dt, fd_t, 1e-5);
    ++checked;
  }
  EXPECT_GT(checked, 1900);
}

// The soft minimum is a lower bound of the least distance within
// log(n) / beta, and its derivatives are exact (seeded sets of 1 to 12
// capsules, 1000 cases).
TEST(ArmOccupancy, SoftClearanceBoundsTheLeastDistanceAndIsExact) {
  RandomStream r(32);
  for (int n = 0; n < 1000; ++n) {
    const int count = 1 + int(r.UniformIndex(12));
    std::vector<Capsule> s0, s1;
    for (int j = 0; j < count; ++j) {
      Capsule c{RandomVector(r, 0.2), RandomVector(r, 0.2), r.Uniform(0.0, 0.03)};
      s0.push_back(c);
      c.a += RandomVector(r, 0.3);
      c.b += RandomVector(r, 0.3);
      s1.push_back(c);
    }
    const ArmOccupancy occ(0.0, 1.0, {s0, s1});
    const Eigen::Vector3d p = RandomVector(r, 0.3);
    const double t = r.Uniform(0.1, 0.9);
    double least = std::numeric_limits<double>::infinity();
    bool near_axis = false;
    for (int j = 0; j < count; ++j) {
      const Capsule c = occ.At(j, t);
      const double d = CapsuleDistance(c, {}, p);
      least = std::min(least, d);
      near_axis = near_axis || d + c.radius_m < 1e-3;
    }
    Eigen::Vector3d d_dp;
    double d_dt;
    const double soft = SoftClearance(occ, p, t, &d_dp, &d_dt);
    EXPECT_LE(soft, least + 1e-12);
    EXPECT_GE(soft, least - std::log(double(count)) / kSoftMinSharpnessPerM - 1e-12);
    if (near_axis) continue;
    const double h = 1e-7;
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector3d e = h * Eigen::Vector3d::Unit(i);
      EXPECT_NEAR(d_dp[i], (SoftClearance(occ, p + e, t) - SoftClearance(occ, p - e, t)) / (2 * h),
                  1e-4);
    }
    EXPECT_NEAR(d_dt, (SoftClearance(occ, p, t + h) - SoftClearance(occ, p, t - h)) / (2 * h),
                1e-4);
  }
}

TEST(ArmOccupancy, InterpolatesBetweenStepsAndHoldsOutside) {
  const Capsule c0{{0, 0, 0}, {1, 0, 0}, 0.01}, c1{{0, 1, 0}, {1, 1, 0}, 0.03};
  const ArmOccupancy occ(2.0, 0.5, {{c0}, {c1}});
  Capsule rate;
  const Capsule mid = occ.At(0, 2.25, &rate);
  EXPECT_NEAR(mid.a.y(), 0.5, 1e-12);
  EXPECT_NEAR(mid.radius_m, 0.02, 1e-12);
  EXPECT_NEAR(rate.b.y(), 2.0, 1e-12);
  EXPECT_NEAR(rate.radius_m, 0.04, 1e-12);
  EXPECT_EQ(occ.At(0, 1.0, &rate).a.y(), 0.0);
  EXPECT_EQ(rate.a.norm(), 0.0);
  EXPECT_EQ(occ.At(0, 9.0, &rate).a.y(), 1.0);
  EXPECT_EQ(rate.a.norm(), 0.0);
  std::string why;
  EXPECT_TRUE(occ.IsValid(&why)) << why;
  EXPECT_FALSE(ArmOccupancy(0.0, 0.0, {{c0}}).IsValid(&why));
  EXPECT_FALSE(ArmOccupancy(0.0, 0.1, {{c0}, {c0, c1}}).IsValid(&why));
  EXPECT_NE(why.find("step 1"), std::string::npos) << why;
}

// The check's points (positions alone, from the frames) are the NLP's, and
// the check's clearance is the least over them and the capsules at t, at
// 1000 seeded configurations and openings.
TEST(ArmOccupancy, TheChecksClearanceIsTheRowsPointsLeastDistance) {
  const LynxModel model = LynxModel::Al5d();
  RandomStream r(11);
  const ArmOccupancy occ(
      0.0, 0.5,
      {{{{0.1, 0.1, 0.1}, {0.3, 0.2, 0.1}, 0.02}, {{0.2, 0, 0}, {0.2, 0, 0.2}, 0.03}},
       {{{0.2, 0.1, 0.0}, {0.3, 0.3, 0.2}, 0.04}, {{0.1, 0, 0}, {0.3, 0, 0.2}, 0.01}}});
  for (int i = 0; i < 1000; ++i) {
    JointVector q;
    for (int j = 0; j < kNumArmJoints; ++j)
      q[j] = r.Uniform(model.lower_limits()[j], model.upper_limits()[j]);
    const double g_mm = r.Uniform(-15.0, 30.0), t = r.Uniform(-0.2, 0.7);
    const double pad_x = internal::PadOffsetM(model.gripper, g_mm);
    const auto points = internal::ClearancePoints(internal::Kinematics(model, q), pad_x);
    const auto spheres = internal::ClearanceSpheres(ForwardKinematicsAllFrames(model, q), pad_x);
    double least = std::numeric_limits<double>::infinity();
    // The points themselves (the table both read, written out): in E the
    // pads' centres at x = +/-pad_x, z = -5 and -25 mm, the palm's at x =
    // +/-15 mm, z = -37 mm; the wrist centre, the forearm's middle, the
    // elbow (DH frames 4 and 2).
    const LynxFramePoses f = ForwardKinematicsAllFrames(model, q);
    const Eigen::Isometry3d& X_BE = f.X_BF[kNumArmJoints];
    const Eigen::Vector3d o4 = f.X_BF[4].translation(), o2 = f.X_BF[2].translation();
    const std::array<std::pair<Eigen::Vector3d, double>, internal::kClearancePoints> golden = {{
        {X_BE * Eigen::Vector3d(pad_x, 0, -0.005), 0.012},
        {X_BE * Eigen::Vector3d(pad_x, 0, -0.025), 0.012},
        {X_BE * Eigen::Vector3d(-pad_x, 0, -0.005), 0.012},
        {X_BE * Eigen::Vector3d(-pad_x, 0, -0.025), 0.012},
        {X_BE * Eigen::Vector3d(0.015, 0, -0.037), 0.016},
        {X_BE * Eigen::Vector3d(-0.015, 0, -0.037), 0.016},
        {o4, 0.02},
        {0.5 * (o4 + o2), 0.02},
        {o2, 0.02},
    }};
    for (std::size_t k = 0; k < points.size(); ++k) {
      EXPECT_LT((points[k].p - golden[k].first).norm(), 1e-12) << k;
      EXPECT_EQ(points[k].radius_m, golden[k].second) << k;
      EXPECT_LT((points[k].p - spheres[k].p).norm(), 1e-15);
      EXPECT_EQ(points[k].radius_m, spheres[k].radius_m);
      for (int j = 0; j < occ.capsule_count(); ++j)
        least =
            std::min(least, CapsuleDistance(occ.At(j, t), {}, points[k].p) - points[k].radius_m);
    }
    EXPECT_NEAR(ArmClearanceM(model, occ, q, t, g_mm), least, 1e-15);
  }
}

TurntableBlockMotion TableBlock(double phase) {
  TurntableMotion m;
  m.center_m = Eigen::Vector2d(0.2, 0.2);
  m.omega_rad_per_s = 0.5;
  m.radius_m = 0.06;
  m.phase_at_ref_rad = phase;
  m.yaw_at_ref_rad = 0.3;
  m.height_m = 0.06;
  return TurntableBlockMotion(m);
}

// An upright bar 6 cm long, 2 cm in radius, that crosses the gripper's
// path: at t_cross it is centred where the plan without it has the gripper
// then, moving across the table at 0.3 m/s (an arm's forearm at 1.5 rad/s).
ArmOccupancy CrossingBar(
    const Eigen::Vector3d& p, double t_cross,
    const Eigen::Vector3d& across = Eigen::Vector3d(1.0, -1.0, 0.0).normalized()) {
  const Eigen::Vector3d along(0.0, 0.0, 1.0);
  std::vector<std::vector<Capsule>> steps;
  for (int k = 0; k <= 30; ++k) {
    const double t = 0.1 * k;
    const Eigen::Vector3d centre = p + 0.3 * (t - t_cross) * across;
    steps.push_back({{centre - 0.03 * along, centre + 0.03 * along, 0.02}});
  }
  return ArmOccupancy(0.0, 0.1, steps);
}

// The least clearance (distance less both radii) of a plan's
// ClearancePoints to the occupancy, every 1 ms from t0 to the plan's end
// (an interception's or a point-to-point move's).
template <typename Plan>
double LeastClearance(const LynxModel& model, const Plan& plan, const ArmOccupancy& occ) {
  double least = std::numeric_limits<double>::infinity();
  for (double t = plan.t0_s; t <= plan.t_end_s(); t += 1e-3) {
    JointVector q, qd;
    plan.Sample(t, &q, &qd);
    for (const auto& c : internal::ClearancePoints(internal::Kinematics(model, q),
                                                   internal::PadOffsetM(model.gripper, 30.0))) {
      for (int j = 0; j < occ.capsule_count(); ++j)
        least = std::min(least, CapsuleDistance(occ.At(j, t), {}, c.p) - c.radius_m);
    }
  }
  return least;
}

// The clearance rows' derivatives (and the rest) against central
// differences, with a bar near the arm's path: linear in time over the
// horizon (two steps), so differences in T cross no step.
TEST(InterceptionNlp, ClearanceRowsAreExact) {
  const LynxModel model = LynxModel::Al5d();
  const InterceptionOptions options;
  const TurntableBlockMotion block = TableBlock(-2.4);
  JointVector q0 = JointVector::Zero(), qd0 = JointVector::Zero();
  qd0[0] = 0.2;
  const Capsule c0{{0.15, 0.05, 0.15}, {0.25, 0.1, 0.2}, 0.02};
  Capsule c1 = c0;
  c1.a += Eigen::Vector3d(0.05, 0.1, -0.05);
  c1.b += Eigen::Vector3d(-0.05, 0.1, 0.0);
  const ArmOccupancy occ(-1.0, 5.0, {{c0}, {c1}});
  internal::SampleGrid grid = internal::SampleGrid::Uniform(2, 4);
  grid = grid.Merged({{{0.1, 0.6, 0.93}, {0.3, 0.71}}});
  const internal::InterceptionNlp nlp(model, options, q0, qd0, 0.0, block, 1, grid, &occ);
  EXPECT_EQ(
      nlp.num_constraints(),
      internal::InterceptionNlp(model, options, q0, qd0, 0.0, block, 1, grid).num_constraints() +
          internal::kClearancePoints * grid.points());
  test::ExpectExactDerivatives(nlp, 17, 50, 0.4, 2.0);
  test::ExpectMaskedRowsMatch(nlp, 17, 10, 0.4, 2.0);
}

// The benchmark's other arm (bench ocp): 12 capsules (two hypotheses'
// links) over 3 s, radii growing; every plan solved with it, interception
// and move, keeps out of it at 1 ms (or, from a start nearer, no nearer
// than 3 mm closer than it), over 40 draws.
TEST(OtherArmBenchmark, PlansSolvedWithTheOtherArmKeepOutOfIt) {
  const LynxModel model = LynxModel::Al5d();
  InterceptionPlanner intercept(model);
  PointToPointPlanner move(model);
  RandomStream rng(7);
  int solved = 0;
  for (int k = 0; k < 40; ++k) {
    const ArmOccupancy other = BenchmarkOtherArm(model, 0.0, rng);
    ASSERT_EQ(other.capsule_count(), 12);
    ASSERT_EQ(other.step_count(), 31);
    EXPECT_NEAR(other.step(30)[0].radius_m - other.step(0)[0].radius_m, 0.05, 1e-12);
    const TurntableBlockMotion block(BenchmarkBlockMotion(rng));
    const JointVector q0 = BenchmarkStartConfiguration(model, rng);
    const double start = ArmClearanceM(model, other, q0, 0.0);
    intercept.Reset();
    const InterceptionResult r =
        intercept.Plan(q0, JointVector::Zero(), 0.0, block, {}, kAllFaces, &other);
    if (r.ok()) {
      ++solved;
      EXPECT_GE(LeastClearance(model, r.plan, other), std::min(0.0, start - 0.003)) << k;
    }
    Eigen::Isometry3d X_to;
    if (!BenchmarkPlace(model, int(rng.UniformIndex(4)), rng, &X_to)) continue;
    const PointToPointResult m = move.Plan(q0, JointVector::Zero(), 0.0, X_to, &other);
    if (m.ok()) {
      ++solved;
      EXPECT_GE(LeastClearance(model, m.plan, other), std::min(0.0, start - 0.003)) << k;
    }
  }
  EXPECT_GE(solved, 20);
}

// A plan keeps its clearance, at 1 ms, from a bar crossing the path that
// the plan without it runs into.
TEST(InterceptionPlanner, KeepsClearOfACapsuleCrossingItsPath) {
  const LynxModel model = LynxModel::Al5d();
  const InterceptionOptions options;
  InterceptionPlanner planner(model, options);
  const TurntableBlockMotion block = TableBlock(-2.4);
  const JointVector q0 = JointVector::Zero(), qd0 = JointVector::Zero();
  const InterceptionResult free = planner.Plan(q0, qd0, 0.0, block);
  ASSERT_TRUE(free.ok()) << free.BriefReport();
  const double t_cross = 0.5 * free.plan.t_approach_s();
  JointVector q, qd;
  free.plan.Sample(t_cross, &q, &qd);
  const ArmOccupancy bar = CrossingBar(EndEffectorPose(model, q).translation(), t_cross);
  EXPECT_LT(LeastClearance(model, free.plan, bar), -0.02);
  planner.Reset();
  const InterceptionResult r = planner.Plan(q0, qd0, 0.0, block, {}, kAllFaces, &bar);
  ASSERT_TRUE(r.ok()) << r.BriefReport();
  // The samples keep other_arm_clearance_m (10 mm) and the check pass at
  // least half of it at its 32 points a segment; the soft minimum is below
  // the least distance. Between the check points at 1 ms: 4 mm of it.
  EXPECT_GE(LeastClearance(model, r.plan, bar), 0.4 * options.trajectory.other_arm_clearance_m);
  // A warm re-plan keeps it too.
  const InterceptionResult warm = planner.Replan(q0, qd0, 0.02, block, {}, &bar);
  ASSERT_TRUE(warm.ok()) << warm.BriefReport();
  EXPECT_GE(LeastClearance(model, warm.plan, bar), 0.4 * options.trajectory.other_arm_clearance_m);
}

// The point-to-point NLP's clearance rows against central differences
// (the scene of point_to_point_test.cc's derivative check, a moving bar
// over the static plates).
TEST(PointToPointNlp, ClearanceRowsAreExact) {
  const LynxModel model = LynxModel::Al5d();
  const PointToPointOptions options;
  const internal::PointToPointEnds ends = examples::DerivativeCheckEnds();
  const Eigen::Vector3d mid = 0.5 * (ends.p_start + ends.p_target) + Eigen::Vector3d(0, 0, 0.1);
  const Capsule c0{mid - Eigen::Vector3d(0.05, 0, 0), mid + Eigen::Vector3d(0, 0.05, 0), 0.02};
  Capsule c1 = c0;
  c1.a += Eigen::Vector3d(0.1, -0.05, -0.05);
  c1.b += Eigen::Vector3d(0.0, 0.1, -0.08);
  const ArmOccupancy occ(-1.0, 6.0, {{c0}, {c1}});
  internal::SampleGrid grid = internal::SampleGrid::Uniform(3, 4);
  grid = grid.Merged({{{0.1}, {0.33, 0.9}, {0.6}}});
  const internal::PointToPointNlp nlp(model, options, ends, grid, &occ);
  EXPECT_EQ(nlp.num_constraints(),
            internal::PointToPointNlp(model, options, ends, grid).num_constraints() +
                internal::kClearancePoints * grid.points());
  test::ExpectExactDerivatives(nlp, 23, 50, 0.3, 2.0);
  test::ExpectMaskedRowsMatch(nlp, 23, 10, 0.3, 2.0);
}

// Every course move (planning_examples.h) with a bar crossing the
// transfer (square to it, from either side) where the plan without it has
// the gripper halfway through: the free plan runs into the bar; a plan
// with it keeps its clearance at 1 ms whenever it is ok, and is ok for
// every move with the bar from one side. (From the other, on the low move
// between the static plates, the bar passes the start as the arm lifts,
// 0.155 s in: the lift and the descent are vertical, of fixed durations,
// so no plan of this shape keeps clear, and the planner says so.)
TEST(PointToPointPlanner, KeepsClearOfACapsuleCrossingItsPath) {
  const LynxModel model = LynxModel::Al5d();
  for (const double side : {1.0, -1.0}) {
    for (const examples::Move& move : examples::CourseMoves()) {
      SCOPED_TRACE(std::string(move.what) + (side > 0 ? ", from the left" : ", from the right"));
      PointToPointOptions options;
      options.clearance_z_m = move.clearance_z_m;
      options.approach_height_m = move.approach_height_m;
      PointToPointPlanner planner(model, options);
      const JointVector q0 = examples::At(move.from), qd0 = JointVector::Zero();
      const PointToPointResult free = planner.Plan(q0, qd0, 0.0, move.to);
      ASSERT_TRUE(free.ok()) << free.BriefReport();
      const double t_cross =
          free.plan.t0_s + free.plan.lift.duration_s + 0.5 * free.plan.transfer.duration_s;
      JointVector q, qd;
      free.plan.Sample(t_cross, &q, &qd);
      const Eigen::Vector3d v = (GeometricJacobian(model, q) * qd).head<3>();
      const Eigen::Vector3d square = side * Eigen::Vector3d(-v.y(), v.x(), 0.0).normalized();
      const ArmOccupancy bar =
          CrossingBar(EndEffectorPose(model, q).translation(), t_cross, square);
      EXPECT_LT(LeastClearance(model, free.plan, bar), -0.01);
      const PointToPointResult r = planner.Plan(q0, qd0, 0.0, move.to, &bar);
      if (side < 0) {
        ASSERT_TRUE(r.ok()) << r.BriefReport();
      }
      if (r.ok()) {
        EXPECT_GE(LeastClearance(model, r.plan, bar),
                  0.4 * options.trajectory.other_arm_clearance_m);
      }
    }
  }
}

// An occupancy that is not finite is refused with a status, not solved.
TEST(InterceptionPlanner, RefusesAnOccupancyNotFinite) {
  const LynxModel model = LynxModel::Al5d();
  InterceptionPlanner planner(model);
  Capsule c{{0, 0, 0}, {std::nan(""), 0, 0}, 0.02};
  const ArmOccupancy bad(0.0, 0.1, {{c}});
  const InterceptionResult r = planner.Plan(JointVector::Zero(), JointVector::Zero(), 0.0,
                                            TableBlock(-2.4), {}, kAllFaces, &bad);
  EXPECT_EQ(r.status, PlanStatus::kInvalidInput);
  EXPECT_NE(r.message.find("occupancy"), std::string::npos) << r.message;
}

}  // namespace
}  // namespace lynxstack::ocp
