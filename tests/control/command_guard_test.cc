#include "lynxstack/control/motion/command_guard.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "lynxstack/core/random_stream.h"
#include "lynxstack/sim/course_sim.h"

namespace lynxstack::control {
namespace {

const LynxModel& Model() {
  static const LynxModel model = LynxModel::Al5d();
  return model;
}

JointCommand RandomWithinLimits(RandomStream& rng) {
  const LynxModel& m = Model();
  JointCommand c;
  for (int i = 0; i < kNumArmJoints; ++i) {
    c.q_ref[i] = rng.Uniform(m.limits[i].lower_rad, m.limits[i].upper_rad);
    const double v = m.limits[i].velocity_rad_per_s;
    c.qd_ref[i] = rng.Uniform(-v, v);
  }
  c.gripper_mm = rng.Uniform(m.gripper.command_min_mm, m.gripper.command_max_mm);
  return c;
}

bool IsHoldOf(const JointCommand& h, const JointCommand& last) {
  return h.q_ref == last.q_ref && h.qd_ref.isZero(0.0) && h.gripper_mm == last.gripper_mm;
}

TEST(CommandGuard, PassesEveryCommandWithinLimitsUnchanged) {
  RandomStream rng(1);
  CommandGuard guard(Model());
  for (int k = 0; k < 5000; ++k) {
    const JointCommand c = RandomWithinLimits(rng);
    const JointCommand out = guard.Apply(c);
    ASSERT_TRUE(out.q_ref == c.q_ref && out.qd_ref == c.qd_ref && out.gripper_mm == c.gripper_mm);
  }
  EXPECT_EQ(guard.statistics().held(), 0);
  // The limits themselves are within.
  JointCommand edge;
  edge.q_ref = Model().upper_limits();
  edge.qd_ref = -Model().velocity_limits();
  edge.gripper_mm = Model().gripper.command_min_mm;
  const JointCommand out = guard.Apply(edge);
  EXPECT_TRUE(out.q_ref == edge.q_ref && out.gripper_mm == edge.gripper_mm);
  EXPECT_EQ(guard.statistics().held(), 0);
}

// Each of the command's eleven numbers made non-finite, or pushed just past
// its limit, in thousands of otherwise valid commands: never applied,
// replaced by the last applied command at rest, and counted by its reason.
TEST(CommandGuard, ReplacesEveryBadEntryByAHoldAndCountsIt) {
  RandomStream rng(2);
  CommandGuard guard(Model());
  const LynxModel& m = Model();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  int non_finite = 0, out_of_limit = 0;
  JointCommand last = guard.Apply(RandomWithinLimits(rng));
  for (int k = 0; k < 4000; ++k) {
    JointCommand c = RandomWithinLimits(rng);
    const int entry = int(rng.UniformIndex(11));
    const int kind = int(rng.UniformIndex(4));  // NaN, +-inf, below, above
    double* x = entry < 5 ? &c.q_ref[entry] : entry < 10 ? &c.qd_ref[entry - 5] : &c.gripper_mm;
    double lo = 0, hi = 0;
    if (entry < 5) {
      lo = m.limits[entry].lower_rad, hi = m.limits[entry].upper_rad;
    } else if (entry < 10) {
      hi = m.limits[entry - 5].velocity_rad_per_s, lo = -hi;
    } else {
      lo = m.gripper.command_min_mm, hi = m.gripper.command_max_mm;
    }
    const double step = 1e-9 * std::max(1.0, std::abs(hi));
    *x = kind == 0   ? nan
         : kind == 1 ? (rng.Uniform01() < 0.5 ? inf : -inf)
         : kind == 2 ? lo - step
                     : hi + step;
    ++(kind < 2 ? non_finite : out_of_limit);
    const JointCommand out = guard.Apply(c);
    ASSERT_TRUE(IsHoldOf(out, last)) << "entry " << entry << " kind " << kind;
    // A good command in between is what later holds hold.
    if (rng.Uniform01() < 0.3) last = guard.Apply(RandomWithinLimits(rng));
  }
  EXPECT_EQ(guard.statistics().non_finite, non_finite);
  EXPECT_EQ(guard.statistics().out_of_limit, out_of_limit);
}

TEST(CommandGuard, BeforeAnyGoodCommandItHoldsTheCourseStart) {
  CommandGuard guard(Model());
  JointCommand bad;
  bad.q_ref[1] = std::numeric_limits<double>::quiet_NaN();
  const JointCommand out = guard.Apply(bad);
  EXPECT_TRUE(out.q_ref.isZero(0.0));
  EXPECT_TRUE(out.qd_ref.isZero(0.0));
  EXPECT_EQ(out.gripper_mm, Model().gripper.command_max_mm);
  EXPECT_EQ(guard.statistics().non_finite, 1);
}

// In the simulator: an arm that reached a pose, then was sent two seconds of
// garbage (NaN, infinities, far outside the limits, in turn) through the
// guard, stays where it was, and the world stays finite.
TEST(CommandGuard, InTheSimulatorGarbageCommandsHoldTheArmStill) {
  sim::SimConfig config;
  config.seed = 3;
  sim::CourseSim world(config);
  CommandGuard guard(Model());
  JointCommand target;
  target.q_ref << 0.4, 0.3, -0.3, 0.6, 0.2;
  target.gripper_mm = 10.0;
  for (int k = 0; k < 150; ++k) {
    ASSERT_TRUE(world.SetCommand(Team::kRed, guard.Apply(target)));
    world.Step();
  }
  const JointVector q_before = world.TrueArmState(Team::kRed).q;
  // (Within the PID's steady-state error under gravity.)
  ASSERT_LT((q_before - target.q_ref).cwiseAbs().maxCoeff(), 0.05);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int k = 0; k < 100; ++k) {
    JointCommand garbage = target;
    switch (k % 4) {
      case 0:
        garbage.q_ref[k % 5] = nan;
        break;
      case 1:
        garbage.gripper_mm = -std::numeric_limits<double>::infinity();
        break;
      case 2:
        garbage.q_ref[k % 5] = 40.0;
        break;
      default:
        garbage.qd_ref[k % 5] = 1e6;
        break;
    }
    const JointCommand applied = guard.Apply(garbage);
    ASSERT_TRUE(world.SetCommand(Team::kRed, applied));
    world.Step();
  }
  EXPECT_EQ(guard.statistics().non_finite, 50);
  EXPECT_EQ(guard.statistics().out_of_limit, 50);
  const ArmState after = world.TrueArmState(Team::kRed);
  ASSERT_TRUE(after.q.allFinite() && after.qd.allFinite());
  EXPECT_LT((after.q - q_before).cwiseAbs().maxCoeff(), 0.02);
  EXPECT_NEAR(after.gripper_mm, 10.0, 1.0);
  for (const BlockState& b : world.TrueBlockStates()) {
    ASSERT_TRUE(b.X_WB.matrix().allFinite()) << b.name;
  }
}

}  // namespace
}  // namespace lynxstack::control
