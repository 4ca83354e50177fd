// The servo in closed loop with the simulated course PID: what it is for is
// that the arm follows a fast planned move and settles where it was sent,
// which the course's plain set-points do not (gravity sag, lag).

#include "lynxstack/control/motion/servo.h"

#include <gtest/gtest.h>

#include "lynxstack/control/motion/joint_path.h"
#include "lynxstack/core/forward_kinematics.h"
#include "lynxstack/sim/course_sim.h"

namespace lynxstack::control {
namespace {

struct Tracking {
  double max_error_m = 0.0;      // gripper centre, during the move
  double settled_error_m = 0.0;  // 1 s after it
};

// Red's gripper from q = 0 to a pose over its static A and back up, each
// leg a rest-to-rest quintic at 90 % of the velocity limits, with the servo
// as configured.
Tracking Track(const ServoOptions& options) {
  sim::SimConfig config;
  config.sensing = sim::SensingConfig::Exact();
  config.initial_blocks = {
      {"cube_static1", Eigen::Isometry3d(Eigen::Translation3d(0.5, 0.5, 0.5))}};
  sim::CourseSim world(config);
  const LynxModel model = LynxModel::Al5d();
  JointServo servo(model, options);
  servo.Reset(JointVector::Zero(), world.TrueArmState(Team::kRed).q);
  const JointVector q1 = (JointVector() << -0.17, 1.0, -0.7, 1.27, 0.0).finished();
  const JointVector acc = (JointVector() << 20, 20, 30, 50, 50).finished();
  JointPath path = JointPath::Hold(0.0, JointVector::Zero());
  path.Append(q1, JointVector::Zero(),
              RestToRestDuration(model, JointVector::Zero(), q1, acc, 0.9));
  const double t_move_end = path.t_end_s();
  Tracking out;
  while (world.time_s() < t_move_end + 1.0) {
    const Observation o = world.Observe(Team::kRed);
    JointVector q, qd, qdd;
    path.Sample(o.t_s + 0.01, &q, &qd, &qdd);
    JointCommand c;
    c.q_ref = servo.SetPoint(q, qd, qdd, o.own.q, 0.02);
    world.SetCommand(Team::kRed, c);
    world.Step();
    path.Sample(world.time_s(), &q, &qd);
    const double e = (EndEffectorPose(model, q).translation() -
                      EndEffectorPose(model, world.TrueArmState(Team::kRed).q).translation())
                         .norm();
    if (world.time_s() <= t_move_end) out.max_error_m = std::max(out.max_error_m, e);
    out.settled_error_m = e;
  }
  return out;
}

TEST(JointServo, PlainSetPointsAreTheDesiredPositions) {
  ServoOptions plain;
  plain.lead = plain.feed_forward = plain.bias = false;
  JointServo servo(LynxModel::Al5d(), plain);
  servo.Reset(JointVector::Zero(), JointVector::Zero());
  const JointVector q = (JointVector() << 0.1, 0.2, -0.3, 0.4, -0.5).finished();
  EXPECT_EQ(servo.SetPoint(q, JointVector::Constant(2.0), JointVector::Constant(9.0), q, 0.02), q);
}

TEST(JointServo, FollowsAFastMoveAndSettlesOnTarget) {
  const Tracking full = Track(ServoOptions{});
  ServoOptions plain;
  plain.lead = plain.feed_forward = plain.bias = false;
  const Tracking bare = Track(plain);
  std::printf(
      "servo: max %.2f mm, settled %.2f mm; plain set-points: max %.2f mm, settled %.2f mm\n",
      1e3 * full.max_error_m, 1e3 * full.settled_error_m, 1e3 * bare.max_error_m,
      1e3 * bare.settled_error_m);
  // Measured: 2-8 mm during the move (the first move starts from the
  // settling's I-term), under 1 mm settled; the plain set-points lag tens of
  // millimetres and settle 5 mm low (the shoulder's clamped I-term).
  EXPECT_LT(full.max_error_m, 0.010);
  EXPECT_LT(full.settled_error_m, 0.001);
  EXPECT_GT(bare.max_error_m, 2.0 * full.max_error_m);
  EXPECT_GT(bare.settled_error_m, 0.003);
}

}  // namespace
}  // namespace lynxstack::control
