#pragma once

// The course's planning scenarios, shared by the planner tests (as Drake's
// solvers/test/*_examples.h are): point-to-point moves a match makes, in
// red's base frame, and the helpers that pose them.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "lynxstack/core/course_world.h"
#include "lynxstack/core/cube_grasps.h"
#include "lynxstack/core/forward_kinematics.h"
#include "lynxstack/core/geometry.h"
#include "lynxstack/core/inverse_kinematics.h"
#include "lynxstack/core/lynx_model.h"
#include "lynxstack/core/turntable_motion.h"
#include "lynxstack/ocp/planning.h"
#include "point_to_point_nlp.h"

namespace lynxstack::ocp::examples {

// A block centre on one of red's plates, in red's base frame, `layer`
// blocks up (0: on the plate).
inline Eigen::Vector3d OnPlate(PlatformKind kind, int layer = 0) {
  const Eigen::Vector3d top =
      X_WBase(Team::kRed).inverse() * FindPlatform(kind, Team::kRed).top_center_W;
  return top + Eigen::Vector3d(0, 0, course::kBlockEdgeM * (0.5 + layer));
}

inline Eigen::Isometry3d Down(const Eigen::Vector3d& p, double yaw) {
  return MakePose(TopGraspRotation(yaw), p);
}

inline JointVector At(const Eigen::Isometry3d& X) {
  const IkResult ik = SolveIk(LynxModel::Al5d(), X);
  return ik.exact() ? ik.solutions.front() : JointVector::Zero();
}

struct Move {
  const char* what;
  Eigen::Isometry3d from, to;
  double clearance_z_m;
  double approach_height_m = 0.04;
  int tower_layers = 0;  // blocks already on the goal below the target
};

// The ends of the point-to-point NLP's derivative checks: static A to
// static B, a start moving, the vertical segments' heights and durations
// given (not derived, so that every segment is exercised).
inline internal::PointToPointEnds DerivativeCheckEnds() {
  const LynxModel model = LynxModel::Al5d();
  internal::PointToPointEnds ends;
  ends.q0 = At(Down(OnPlate(PlatformKind::kStaticA), 0.3));
  ends.qd0 << 0.1, 0.0, -0.2, 0.0, 0.3;
  ends.q_g = At(Down(OnPlate(PlatformKind::kStaticB), -0.4));
  ends.p_start = EndEffectorPose(model, ends.q0).translation();
  ends.p_target = EndEffectorPose(model, ends.q_g).translation();
  ends.yaw_start = 0.3;
  ends.yaw_target = -0.4;
  ends.z_lift = 0.09;
  ends.z_hover = 0.09;
  ends.tau_lift_s = 0.4;
  ends.tau_descent_s = 0.5;
  return ends;
}

// The moves of a match: to a static pick, a carry to the goal, onto a
// one-block tower, low to low between the static platforms.
inline std::vector<Move> CourseMoves() {
  const Eigen::Vector3d goal = OnPlate(PlatformKind::kGoal);
  return {
      {"hover to a static pick", Down(Eigen::Vector3d(0.2, 0.1, 0.12), 0.0),
       Down(OnPlate(PlatformKind::kStaticA), 0.4), 0.085},
      {"static A to the goal", Down(OnPlate(PlatformKind::kStaticA), 0.4), Down(goal, 0.2), 0.085},
      // Onto a one-block tower: the carried block's centre stays 2 cm above
      // the tower's top (its bottom 1 cm). The hover is 2 cm above the
      // target (a top grasp over the goal reaches centres up to ~0.095 m).
      {"static B onto the tower", Down(OnPlate(PlatformKind::kStaticB), -0.3),
       Down(OnPlate(PlatformKind::kGoal, 1), 0.2), goal.z() + 0.5 * course::kBlockEdgeM + 0.02,
       0.02, 1},
      // Low to low, side by side: the case one quintic could not do.
      {"static A to static B", Down(OnPlate(PlatformKind::kStaticA), 0.0),
       Down(OnPlate(PlatformKind::kStaticB), 0.7), 0.085},
  };
}

// Blocks on the turntable, seen from red's base (the table's centre at
// (0.2, 0.2), block centres at 0.06 m), at phases where they pass in front
// of red's arm, turning at 0.5 rad/s at 60 mm.
inline std::vector<TurntableMotion> InterceptionBlocks() {
  std::vector<TurntableMotion> blocks;
  for (const double phase : {-2.6, -2.2, -1.8, -3.0}) {
    TurntableMotion m;
    m.center_m = Eigen::Vector2d(0.2, 0.2);
    m.omega_rad_per_s = 0.5;
    m.radius_m = 0.06;
    m.phase_at_ref_rad = phase;
    m.yaw_at_ref_rad = 0.3;
    m.height_m = 0.06;
    blocks.push_back(m);
  }
  return blocks;
}

// The solvers each scenario runs with: Ipopt with each Hessian it can be
// given, and the SLSQP peer (on the same NLP, start and check pass).
struct SolverCase {
  const char* name;
  bool slsqp;
  HessianMode hessian;
  bool closed_form_first = false;  // point-to-point only: the closed form before Ipopt
};

inline std::vector<SolverCase> EverySolver() {
  return {{"IpoptForward", false, HessianMode::kForwardDifferenceOfGradient},
          {"IpoptCentral", false, HessianMode::kCentralDifferenceOfGradient},
          {"IpoptLbfgs", false, HessianMode::kLimitedMemory},
          {"Slsqp", true, HessianMode::kForwardDifferenceOfGradient}};
}

// For INSTANTIATE_TEST_SUITE_P: the case's name.
inline std::string SolverName(const ::testing::TestParamInfo<SolverCase>& info) {
  return info.param.name;
}

}  // namespace lynxstack::ocp::examples
