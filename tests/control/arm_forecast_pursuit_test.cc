// The forecast's chaser (ArmHypothesis::kPursuit): believed of an arm run
// by the rammer policy's own rule against a moving own gripper, never of an
// arm that moves as much on a track of its own, and disbelieved once the
// arm stops following; while believed, the occupancy holds the arm's whole
// gripper-down reach. And the reach itself against the arm's geometry.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <vector>

#include "lynxstack/control/belief/arm_forecast.h"
#include "lynxstack/control/belief/gripper_down.h"
#include "lynxstack/control/policies/hostile_policies.h"
#include "lynxstack/core/forward_kinematics.h"

namespace lynxstack::control {
namespace {

const LynxModel kArm = LynxModel::Al5d();

// The gripper-down joints of `team`'s arm over p_W (gripper_down.h),
// nearest q_ref; q_ref itself if none reaches it.
JointVector GripperDownJoints(Team team, const Eigen::Vector3d& p_W, const JointVector& q_ref) {
  JointVector q = q_ref;
  return GripperDownOver(kArm, X_WBase(team).inverse() * p_W, q_ref, &q) ? q : q_ref;
}

// Red's gripper circles over the table (world frame): 5 cm about a point
// 2.8 cm from the axis towards red's base, 10 cm up, once every 4 s; all
// within red's reach, and most within blue's.
Eigen::Vector3d RedGripper_W(double t) {
  const double a = 2.0 * M_PI * t / 4.0;
  return {-0.02 + 0.05 * std::cos(a), -0.02 + 0.05 * std::sin(a), 0.10};
}

// Blue's joints at each tick from `blue_step` (given the observation blue
// sees, its joints now), red's forecast of it fed at every tick to t_end;
// `each` sees the forecast after every update.
void PlayAgainstCirclingRed(const std::function<JointVector(const Observation&)>& blue_step,
                            double t_end, ArmForecast* f,
                            const std::function<void(double, const ArmForecast&)>& each = {}) {
  JointVector q_red = JointVector::Zero(), q_blue = JointVector::Zero();
  for (int k = 0; k * kControlPeriodS <= t_end + 1e-9; ++k) {
    const double t = k * kControlPeriodS;
    const JointVector q_prev = q_red;
    q_red = GripperDownJoints(Team::kRed, RedGripper_W(t), q_red);
    ASSERT_TRUE(k == 0 || q_red != q_prev) << "red does not reach its circle at " << t;
    Observation o;
    o.t_s = t;
    o.team = Team::kBlue;
    o.own.q = q_blue;
    o.opponent.q = q_red;
    const JointVector q_next = blue_step(o);
    ArmState blue;
    blue.q = q_blue;
    blue.qd = (q_next - q_blue) / kControlPeriodS;
    f->Update(t, blue, {}, EndEffectorPose(kArm, q_red).translation());
    if (each) each(t, *f);
    q_blue = q_next;
  }
}

TEST(ArmForecastPursuit, AnArmThatChasesTheOwnGripperIsBelievedAChaser) {
  RammerPolicy rammer(Team::kBlue);
  ArmForecast f(kArm, Team::kRed);
  double believed_at = -1.0;
  PlayAgainstCirclingRed([&](const Observation& o) { return rammer.Step(o).q_ref; }, 10.0, &f,
                         [&](double t, const ArmForecast& g) {
                           if (believed_at < 0 && g.pursuit_usable()) believed_at = t;
                         });
  // The evidence takes its 2 s of following, after the first 1 s score
  // (a second of history): not before 2.98 s.
  EXPECT_GE(believed_at, 2.9);
  EXPECT_LE(believed_at, 5.0);
  EXPECT_TRUE(f.pursuit_usable());
  EXPECT_GT(f.weights()[std::size_t(int(ArmHypothesis::kPursuit))], 0.5);
  // The occupancy's every step holds the reach: a vertical capsule about
  // blue's base axis, the reach and a pad in radius.
  const ocp::ArmOccupancy occupancy = f.Occupancy();
  const Eigen::Vector3d blue_base_R =
      X_WBase(Team::kRed).inverse() * X_WBase(Team::kBlue) * Eigen::Vector3d::Zero();
  const double radius = f.reach_radius_m() + ArmForecastOptions().pad_radius_m;
  for (int k = 0; k < occupancy.step_count(); ++k) {
    int found = 0;
    for (const ocp::Capsule& c : occupancy.step(k)) {
      found += std::abs(c.radius_m - radius) < 1e-12 &&
               (c.a - blue_base_R).head<2>().norm() < 1e-9 &&
               (c.b - blue_base_R).head<2>().norm() < 1e-9 && c.a.z() < 0.0 && c.b.z() > 0.3;
    }
    EXPECT_EQ(found, 1) << "step " << k;
  }
  // An update without the own gripper forgets it.
  ArmState blue;
  blue.q = f.Predict(ArmHypothesis::kStill, 0.0);
  f.Update(f.t_s() + kControlPeriodS, blue, {});
  EXPECT_FALSE(f.pursuit_usable());
}

TEST(ArmForecastPursuit, AnArmOnATrackOfItsOwnIsNeverBelievedAChaser) {
  // Blue's gripper sweeps the chord through the table's axis across the
  // line between the bases, 8 cm either way every 4 s (as the sweeper
  // does, 10 cm up): it moves as fast as red's, after nothing.
  ArmForecast f(kArm, Team::kRed);
  int believed = 0;
  JointVector q = JointVector::Zero();
  PlayAgainstCirclingRed(
      [&](const Observation& o) {
        const Eigen::Vector3d p = Eigen::Vector3d(0.08, -0.08, 0.0) / std::sqrt(2.0) *
                                      std::sin(2.0 * M_PI * o.t_s / 4.0) +
                                  Eigen::Vector3d(0.0, 0.0, 0.10);
        const JointVector target = GripperDownJoints(Team::kBlue, p, q);
        const JointVector step = kArm.velocity_limits() * kControlPeriodS;
        q += (target - q).cwiseMax(-step).cwiseMin(step);
        return q;
      },
      20.0, &f, [&](double, const ArmForecast& g) { believed += g.pursuit_usable(); });
  EXPECT_EQ(believed, 0);
  EXPECT_EQ(f.weights()[std::size_t(int(ArmHypothesis::kPursuit))], 0.0);
}

// The rule, open loop: red's gripper keeps circling within blue's reach
// (in a match the reach in the occupancy keeps it out, arm_forecast.h).
TEST(ArmForecastPursuit, AChaserThatStopsFollowingIsDisbelieved) {
  RammerPolicy rammer(Team::kBlue);
  ArmForecast f(kArm, Team::kRed);
  JointVector held = JointVector::Zero();
  double believed_until = -1.0;
  PlayAgainstCirclingRed(
      [&](const Observation& o) {
        if (o.t_s < 8.0) held = rammer.Step(o).q_ref;
        return held;  // from 8 s on it holds where it is
      },
      14.0, &f,
      [&](double t, const ArmForecast& g) {
        if (g.pursuit_usable()) believed_until = t;
      });
  EXPECT_GE(believed_until, 8.0);
  EXPECT_LE(believed_until, 10.0);  // within 2 s of red moving on unfollowed
  EXPECT_FALSE(f.pursuit_usable());
}

// The reach against the arm's geometry: gripper down, the wrist centre is
// d5 above the gripper, so at height z the two links stretched out reach
// sqrt((a2 + a3)^2 - (z + d5 - d1)^2) from the shoulder's axis, most at
// the lowest height (0.04 m, above d1 - d5): 0.3319 m. The reach is no
// more than that; the shoulder's limit (q2 <= 1.4 rad) keeps the links
// from quite stretching out there (0.7 mm short), so it is within 2 mm of
// it, reached (1 mm inside) there, and no height reaches 1 mm beyond it.
TEST(ArmForecastPursuit, TheReachIsTheArmsGripperDownReach) {
  const double reach = GripperDownReachM(kArm);
  const double a2 = kArm.upper_arm_length_m(), a3 = kArm.forearm_length_m(),
               d1 = kArm.base_height_m(), d5 = kArm.wrist_to_tool_m();
  const double two_links = std::sqrt(std::pow(a2 + a3, 2) - std::pow(0.04 + d5 - d1, 2));
  EXPECT_LE(reach, two_links + 1e-9);
  EXPECT_GE(reach, two_links - 0.002);
  const auto reaches = [](double r, double z) {
    const Eigen::Vector3d p = X_WBase(Team::kBlue) * Eigen::Vector3d(r, 0.0, z);
    const JointVector q = GripperDownJoints(Team::kBlue, p, JointVector::Zero());
    const Eigen::Vector3d got = X_WBase(Team::kBlue) * EndEffectorPose(kArm, q).translation();
    return (got - p).norm() < 1e-6;
  };
  EXPECT_TRUE(reaches(reach - 0.001, 0.04));
  for (double z = 0.04; z <= 0.30 + 1e-9; z += 0.005) EXPECT_FALSE(reaches(reach + 0.001, z));
}

}  // namespace
}  // namespace lynxstack::control
