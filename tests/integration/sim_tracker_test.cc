// The loop closed between two modules: the simulator's camera feeds the
// online turntable tracker, observation by observation, as a policy will.

#include <gtest/gtest.h>

#include <cmath>

#include "lynxstack/estimators/turntable_tracker.h"
#include "lynxstack/sim/course_sim.h"

namespace lynxstack {
namespace {

TEST(SimToTracker, TracksTheSimulatedTurntableFromCameraObservations) {
  sim::SimConfig config;
  config.seed = 3;
  sim::CourseSim world(config);  // camera sensing, 0.5 rad/s
  estimators::TurntableTracker tracker;
  int ok = 0, updates = 0;
  double worst_after_warmup = 0.0;
  for (int tick = 0; tick < 250; ++tick) {  // 5 s
    world.Step();
    const Observation o = world.Observe(Team::kRed);
    const estimators::TrackerStatus s = tracker.Update(o.blocks);
    ++updates;
    if (s != estimators::TrackerStatus::kOk) continue;
    ++ok;
    if (o.t_s > 1.5) {
      worst_after_warmup =
          std::max(worst_after_warmup, std::abs(tracker.estimate().omega_rad_per_s - 0.5));
    }
  }
  // A first estimate within the first window, then every update solves.
  EXPECT_GT(ok, updates - 60);
  // The static blocks never enter the model; the five dynamic ones do.
  EXPECT_EQ(tracker.estimate().tracks.size(), 5u);
  // Within 3 of its own sigma plus the simulator's friction creep (about
  // 4e-4 rad/s at most in yaw).
  EXPECT_LT(worst_after_warmup, 3 * tracker.omega_std_rad_per_s() + 5e-3);
  EXPECT_NEAR(tracker.estimate().omega_rad_per_s, 0.5, 3 * tracker.omega_std_rad_per_s() + 4e-4);
  // The prediction of a block half a second ahead lands on the simulator's
  // truth within its predicted uncertainty (3 sigma + 1 mm for the creep).
  const double t_future = world.time_s() + 0.5;
  const std::optional<estimators::PredictedPose> p = tracker.Predict("cube_dynamic1", t_future);
  ASSERT_TRUE(p.has_value());
  for (int tick = 0; tick < 25; ++tick) world.Step();
  Eigen::Vector3d truth = Eigen::Vector3d::Zero();
  for (const BlockState& b : world.TrueBlockStates()) {
    if (b.name == "cube_dynamic1") truth = b.X_WB.translation();
  }
  const double sigma = std::sqrt(p->covariance.topLeftCorner<2, 2>().trace());
  EXPECT_LT((p->p_W - truth).head<2>().norm(), 3 * sigma + 0.001);
}

}  // namespace
}  // namespace lynxstack
