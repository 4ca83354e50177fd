// The planners and the estimators fed what a bad day feeds them: NaN poses,
// unreachable targets, empty and one-sample windows, a table at rest and one
// at 10 rad/s, a block that teleports. Each returns a status; no exception
// escapes (EXPECT_NO_THROW), nothing hangs (the test's timeout), and what an
// ok status comes with is finite.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "lynxstack/core/cube_grasps.h"
#include "lynxstack/core/geometry.h"
#include "lynxstack/core/inverse_kinematics.h"
#include "lynxstack/core/lynx_model.h"
#include "lynxstack/estimators/synthetic_log.h"
#include "lynxstack/estimators/turntable_fit.h"
#include "lynxstack/estimators/turntable_tracker.h"
#include "lynxstack/ocp/interception.h"
#include "lynxstack/ocp/point_to_point.h"

namespace lynxstack {
namespace {

using estimators::FitStatus;
using estimators::TrackerStatus;

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

estimators::SyntheticLog Log(double omega, double duration_s = 6.0, std::uint64_t seed = 1) {
  estimators::SyntheticLogSpec spec;
  spec.truth.omega_rad_per_s = omega;
  spec.truth.height_m = 0.06;
  const double radii[] = {0.06, 0.07, 0.05};
  for (int i = 0; i < 3; ++i) {
    spec.truth.tracks.push_back(
        {BlockName(BlockKind::kDynamic, i + 1), radii[i], 2.0 * i, 0.3 * i});
  }
  spec.duration_s = duration_s;
  return estimators::MakeSyntheticLog(spec, seed);
}

void ExpectFiniteIfOk(const estimators::TurntableFitResult& fit) {
  if (!fit.ok()) {
    EXPECT_FALSE(fit.message.empty()) << estimators::ToString(fit.status);
    return;
  }
  EXPECT_TRUE(std::isfinite(fit.estimate.omega_rad_per_s));
  EXPECT_TRUE(fit.estimate.center_m.allFinite());
  EXPECT_GE(fit.omega_std_rad_per_s, 0.0);
}

// Feeds samples to a tracker in 20 ms ticks; returns the last status.
TrackerStatus Track(estimators::TurntableTracker& tracker,
                    const std::vector<BlockSample>& samples) {
  TrackerStatus last = TrackerStatus::kWaiting;
  std::size_t k = 0;
  for (double t = 0.02; k < samples.size(); t += 0.02) {
    std::vector<BlockSample> batch;
    while (k < samples.size() && samples[k].capture_time_s <= t + 1e-9)
      batch.push_back(samples[k++]);
    EXPECT_NO_THROW(last = tracker.Update(batch));
    if (tracker.has_estimate()) {
      EXPECT_TRUE(std::isfinite(tracker.estimate().omega_rad_per_s)) << "t = " << t;
      EXPECT_FALSE(std::isnan(tracker.omega_std_rad_per_s())) << "t = " << t;
    }
  }
  return last;
}

TEST(AdversarialEstimator, EmptyAndOneSampleWindows) {
  estimators::TurntableFitResult fit;
  EXPECT_NO_THROW(fit = estimators::FitTurntable({}, {}));
  EXPECT_EQ(fit.status, FitStatus::kTooFewSamples);
  const estimators::SyntheticLog log = Log(0.5);
  EXPECT_NO_THROW(fit = estimators::FitTurntable({log.samples.front()}, {}));
  EXPECT_FALSE(fit.ok());
  ExpectFiniteIfOk(fit);

  estimators::TurntableTracker tracker;
  TrackerStatus status = TrackerStatus::kOk;
  EXPECT_NO_THROW(status = tracker.Update({}));
  EXPECT_EQ(status, TrackerStatus::kWaiting);
  EXPECT_NO_THROW(status = tracker.Update({log.samples.front()}));
  EXPECT_EQ(status, TrackerStatus::kWaiting);
  EXPECT_FALSE(tracker.has_estimate());
  // The same sample again and again: still one sample.
  for (int k = 0; k < 100; ++k) EXPECT_NO_THROW(tracker.Update({log.samples.front()}));
  EXPECT_FALSE(tracker.has_estimate());
}

TEST(AdversarialEstimator, NanPosesAreRefusedNotPassedOn) {
  estimators::SyntheticLog log = Log(0.5);
  for (std::size_t i = 0; i < log.samples.size(); i += 7) {
    log.samples[i].X_WB.translation()[int(i % 3)] = kNan;
  }
  estimators::TurntableFitResult fit;
  EXPECT_NO_THROW(fit = estimators::FitTurntable(log.samples, {}));
  EXPECT_EQ(fit.status, FitStatus::kInvalidInput);

  estimators::TurntableTracker tracker;
  Track(tracker, log.samples);
  // The finite six sevenths still give the rate.
  ASSERT_TRUE(tracker.has_estimate());
  EXPECT_NEAR(tracker.estimate().omega_rad_per_s, 0.5, 0.02);
}

TEST(AdversarialEstimator, ATableAtRestHasNoRateToFit) {
  const estimators::SyntheticLog log = Log(0.0);
  estimators::TurntableFitResult fit;
  EXPECT_NO_THROW(fit = estimators::FitTurntable(log.samples, {}));
  EXPECT_EQ(fit.status, FitStatus::kNoMovingBlocks);
  estimators::TurntableTracker tracker;
  Track(tracker, log.samples);
  EXPECT_FALSE(tracker.has_estimate());
}

// 10 rad/s seen at 30 Hz: a third of a radian a frame, the yaw (mod a
// quarter turn) aliased. The fit says so by a status or finds the rate;
// it never returns a NaN.
TEST(AdversarialEstimator, TenRadiansASecond) {
  for (const double omega : {10.0, -10.0}) {
    const estimators::SyntheticLog log = Log(omega, 3.0);
    estimators::TurntableFitResult fit;
    EXPECT_NO_THROW(fit = estimators::FitTurntable(log.samples, {}));
    ExpectFiniteIfOk(fit);
    if (fit.ok()) {
      EXPECT_NEAR(fit.estimate.omega_rad_per_s, omega, 0.05);
    }
    estimators::TurntableTracker tracker;
    Track(tracker, log.samples);
  }
}

// A block that jumps 5 cm and goes on from there (someone put it back
// elsewhere): the fit and the tracker survive it and keep a finite rate.
TEST(AdversarialEstimator, ATeleportedBlock) {
  estimators::SyntheticLog log = Log(0.5);
  const std::string& name = log.samples.front().name;
  for (BlockSample& s : log.samples) {
    if (s.name == name && s.capture_time_s > 3.0) {
      s.X_WB.translation() += Eigen::Vector3d(0.05, -0.03, 0.0);
    }
  }
  estimators::TurntableFitResult fit;
  EXPECT_NO_THROW(fit = estimators::FitTurntable(log.samples, {}));
  ExpectFiniteIfOk(fit);
  ASSERT_TRUE(fit.ok()) << fit.message;  // the other two blocks pin it down
  EXPECT_NEAR(fit.estimate.omega_rad_per_s, 0.5, 0.02);
  estimators::TurntableTracker tracker;
  Track(tracker, log.samples);
  ASSERT_TRUE(tracker.has_estimate());
  EXPECT_NEAR(tracker.estimate().omega_rad_per_s, 0.5, 0.03);
}

// --- planners ---------------------------------------------------------------

ocp::TurntableBlockMotion Block(double omega, double radius = 0.06,
                                const Eigen::Vector2d& center = {0.2, 0.2}) {
  TurntableMotion m;
  m.center_m = center;
  m.omega_rad_per_s = omega;
  m.radius_m = radius;
  m.phase_at_ref_rad = -2.4;
  m.yaw_at_ref_rad = 0.3;
  m.height_m = 0.06;
  return ocp::TurntableBlockMotion(m);
}

void ExpectStatusOrFinitePlan(const ocp::InterceptionResult& r) {
  if (r.status != ocp::PlanStatus::kSolved && r.status != ocp::PlanStatus::kAcceptable) return;
  for (double s = 0.0; s <= 1.0; s += 0.05) {
    JointVector q, qd;
    r.plan.Sample(r.plan.t0_s + s * (r.plan.t_end_s() - r.plan.t0_s), &q, &qd);
    ASSERT_TRUE(q.allFinite() && qd.allFinite());
  }
}

TEST(AdversarialPlanner, InterceptionStatusesForEveryBadInput) {
  const LynxModel model = LynxModel::Al5d();
  ocp::InterceptionPlanner planner(model);
  const JointVector zero = JointVector::Zero();
  ocp::InterceptionResult r;
  // A NaN in the block's motion, in the start, in the start time.
  for (int field = 0; field < 4; ++field) {
    TurntableMotion m = Block(0.5).motion();
    (field == 0   ? m.radius_m
     : field == 1 ? m.omega_rad_per_s
     : field == 2 ? m.center_m.x()
                  : m.height_m) = kNan;
    EXPECT_NO_THROW(r = planner.Plan(zero, zero, 0.0, ocp::TurntableBlockMotion(m)));
    EXPECT_EQ(r.status, ocp::PlanStatus::kInvalidInput) << "field " << field;
  }
  JointVector bad = zero;
  bad[2] = std::numeric_limits<double>::infinity();
  EXPECT_NO_THROW(r = planner.Plan(zero, bad, 0.0, Block(0.5)));
  EXPECT_EQ(r.status, ocp::PlanStatus::kInvalidInput);
  EXPECT_NO_THROW(r = planner.Plan(zero, zero, kNan, Block(0.5)));
  EXPECT_EQ(r.status, ocp::PlanStatus::kInvalidInput);
  // Out of reach: a table a metre away.
  EXPECT_NO_THROW(r = planner.Plan(zero, zero, 0.0, Block(0.5, 0.06, {1.0, 1.0})));
  EXPECT_EQ(r.status, ocp::PlanStatus::kNoStart);
  // A warm re-plan after a NaN is a cold one that says so too.
  EXPECT_NO_THROW(r = planner.Replan(zero, zero, kNan, Block(0.5)));
  EXPECT_EQ(r.status, ocp::PlanStatus::kInvalidInput);
}

TEST(AdversarialPlanner, InterceptionAtRestAndAtTenRadiansASecond) {
  const LynxModel model = LynxModel::Al5d();
  for (const double omega : {0.0, 10.0, -10.0}) {
    ocp::InterceptionPlanner planner(model);
    ocp::InterceptionResult r;
    EXPECT_NO_THROW(r = planner.Plan(JointVector::Zero(), JointVector::Zero(), 0.0, Block(omega)));
    ExpectStatusOrFinitePlan(r);
    // At rest it is an ordinary grasp; at 10 rad/s (0.6 m/s at the pads),
    // beyond what the joints' speed limits can co-move with.
    if (omega == 0.0) {
      EXPECT_TRUE(r.status == ocp::PlanStatus::kSolved || r.status == ocp::PlanStatus::kAcceptable)
          << ocp::ToString(r.status);
    } else {
      EXPECT_NE(r.status, ocp::PlanStatus::kSolved) << omega;
    }
  }
}

TEST(AdversarialPlanner, PointToPointStatusesForEveryBadInput) {
  const LynxModel model = LynxModel::Al5d();
  ocp::PointToPointPlanner planner(model);
  // It starts gripper down, as every move of a match does.
  const IkResult start =
      SolveIk(model, MakePose(TopGraspRotation(0.0), Eigen::Vector3d(0.2, 0.0, 0.12)));
  ASSERT_TRUE(start.exact());
  const JointVector q0 = start.solutions.front();
  const JointVector zero = JointVector::Zero();
  const Eigen::Isometry3d down = MakePose(TopGraspRotation(0.2), Eigen::Vector3d(0.25, 0.0, 0.05));
  ocp::PointToPointResult r;
  Eigen::Isometry3d nan_target = down;
  nan_target.translation().x() = kNan;
  EXPECT_NO_THROW(r = planner.Plan(q0, zero, 0.0, nan_target));
  EXPECT_EQ(r.status, ocp::PlanStatus::kInvalidInput);
  JointVector bad = q0;
  bad[0] = kNan;
  EXPECT_NO_THROW(r = planner.Plan(bad, zero, 0.0, down));
  EXPECT_EQ(r.status, ocp::PlanStatus::kInvalidInput);
  const Eigen::Isometry3d far = MakePose(TopGraspRotation(0.2), Eigen::Vector3d(2.0, 0.0, 0.05));
  EXPECT_NO_THROW(r = planner.Plan(q0, zero, 0.0, far));
  EXPECT_EQ(r.status, ocp::PlanStatus::kNoStart) << r.message;
  // Not gripper down: refused by name.
  const Eigen::Isometry3d sideways = MakePose(RotX(M_PI / 2), Eigen::Vector3d(0.25, 0.0, 0.05));
  EXPECT_NO_THROW(r = planner.Plan(q0, zero, 0.0, sideways));
  EXPECT_EQ(r.status, ocp::PlanStatus::kInvalidInput);
  // And a reachable target plans.
  EXPECT_NO_THROW(r = planner.Plan(q0, zero, 0.0, down));
  EXPECT_TRUE(r.status == ocp::PlanStatus::kSolved || r.status == ocp::PlanStatus::kAcceptable)
      << ocp::ToString(r.status) << ": " << r.message;
}

}  // namespace
}  // namespace lynxstack
