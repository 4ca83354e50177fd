#pragma once

// Interception of a moving block, as a small nonlinear program solved by
// Ipopt: a joint trajectory from the arm's current state that arrives above
// the block, descends onto it, and meets it moving with it.
//
// The trajectory, from t0 (all in the robot's base frame):
//   approach  [t0, t_a],       t_a = t0 + T (T free):   a QuinticSegment from
//             (q0, qd0) to (q_a, qd_a);
//   descent   [t_a, t_g],      t_g = t_a + tau_d:        a QuinticSegment from
//             (q_a, qd_a) to (q_g, qd_g);
//   co-moving [t_g, t_g + tau_c]: q_g + qd_g (t - t_g), while the fingers close.
// At t_a the gripper hovers approach_height above the block, pointing down,
// its fingers across two faces, moving with the block; at t_g the same at
// the block's centre. Decision variables x = (q_a, qd_a, q_g, qd_g, T): 21.
//
// Equalities (10 at each of t_a and t_g): p_E(q) = p_block(t) + h e_z (3);
// z_E . e_r = 0 (the approach axis vertical: z_E always lies in the arm's
// plane, so one equation); x_E . m(t) = 0 with m normal to the chosen face
// normal (fingers across two faces); J_v(q) qd = v_block(t) (3); omega_E . n
// = 0 (stays vertical) and omega_E . e_z = yaw rate (turns with the block).
// Inequalities at samples of both segments: joint position, velocity and
// acceleration limits (tightened by limit_margin; the samples are refined
// until the trajectory keeps within half the margin on a fine grid, so
// that it stays inside the true limits between samples); during the whole
// approach the gripper, the wrist centre and the elbow stay above
// keep_out_z where they are over the turntable (InterceptionOptions); during the
// descent the gripper stays within corridor_radius of the block's vertical
// and not below its centre; after t_g + tau_c the gripper is still within
// co_move_tolerance of the block. Objective: T + effort_weight * (the sum of
// squared sampled accelerations times their time step): the soonest
// interception, then the gentlest.
//
// First derivatives are exact (analytic kinematics: GeometricJacobian,
// TwistJacobianWrtQ; QuinticSegment's derivatives; the block motion's); the
// Hessian of the Lagrangian is forward differences of that exact gradient
// by default (TrajectorySettings::hessian, planning.h).

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "lynxstack/core/lynx_model.h"
#include "lynxstack/ocp/block_motion.h"
#include "lynxstack/ocp/planning.h"
#include "lynxstack/ocp/quintic_segment.h"

namespace lynxstack::ocp {

struct InterceptionOptions {
  double approach_height_m = 0.03;
  double descent_duration_s = 0.25;
  double co_move_duration_s = 0.3;
  double min_approach_duration_s = 0.15;
  double max_approach_duration_s = 3.0;
  // Limits, sample grid, solver (planning.h); here the coarse grid is one
  // sample per segment (s = 1/2) and the check pass adds the points where
  // the trajectory breaks a limit between samples: a smaller NLP for most
  // solves (what it saves is in docs/BENCHMARKS.md, "Interception").
  TrajectorySettings trajectory = [] {
    TrajectorySettings t;
    t.samples_per_segment = 2;
    return t;
  }();
  // The keep-out over the turntable, for the gripper, the wrist centre and
  // the elbow over the whole approach: z >= keep_out_z within keep_out_radius of
  // keep_out_center (base frame; the turntable's centre is at (0.2, 0.2) in
  // either robot's base frame, its radius 0.1 m, its blocks' tops at 0.07
  // m), the bound falling smoothly to the ground within keep_out_falloff
  // beyond it: z + k max(0, |p_xy - c|^2 - R^2)^2 >= keep_out_z.
  double keep_out_z_m = 0.085;
  Eigen::Vector2d keep_out_center_m = Eigen::Vector2d(0.2, 0.2);
  double keep_out_radius_m = 0.13;
  double keep_out_falloff_m = 0.03;
  double corridor_radius_m = 0.005;
  double co_move_tolerance_m = 0.003;
  // The gripper command (mm) the fingers come down with: fully open by
  // default; less open, the pads clear more neighbours (they are checked at
  // this opening), and must still clear the block by 2 mm a side (>= 13.5).
  double approach_gripper_mm = 30.0;
  int cold_start_retries = 2;  // a failed cold Plan restarts from the next approach duration
  // Ipopt iterations a warm re-plan (Replan) may spend, summed over its
  // check pass's re-solves; beyond them it returns kIterationLimit and the
  // caller keeps the plan it has. Over the tuning seeds 1-30 (camera) the
  // re-plans that succeeded took 2 to 27 iterations (median 6), those that
  // failed 17 to 52, at about 1.5 ms each (docs/BENCHMARKS.md).
  int replan_max_iterations = 20;
  // Ipopt iterations each start of a cold Plan may spend, its re-solves
  // included. On the tuning seeds (1-30 against seed, exact; 1-15 alone,
  // camera; 1-10 against the rammer) every start that succeeded took at
  // most 39; the ones that failed (an infeasible problem, found by Ipopt's
  // restoration phase at 2 to 4 ms an iteration) 16 to 109.
  int cold_start_max_iterations = 40;

  bool IsValid(std::string* why) const;
};

using InterceptionStatus = PlanStatus;  // kNoStart: no top grasp reachable within the horizon

// Which faces a plan may close the fingers across: bit k for face k (the
// fingers along the block motion's yaw + k pi/2).
inline constexpr unsigned kAllFaces = 0xF;

struct InterceptionPlan {
  double t0_s = 0.0;
  QuinticSegment approach;
  QuinticSegment descent;
  double co_move_duration_s = 0.0;
  int face_index = 0;  // the block face the fingers close across, 0..3

  double t_approach_s() const { return t0_s + approach.duration_s; }
  double t_grasp_s() const { return t_approach_s() + descent.duration_s; }
  double t_end_s() const { return t_grasp_s() + co_move_duration_s; }
  // Joint positions and velocities at t (clamped to [t0, t_end]).
  void Sample(double t_s, JointVector* q, JointVector* qd) const;
};

// The summary (status, Ipopt's code, iterations, ..., planning.h) and the plan.
struct InterceptionResult : SolverSummary {
  InterceptionPlan plan;
  int cold_starts = 0;  // starting points tried (cold Plan; 0 for a warm re-plan)
  int grid_points = 0;  // samples per solve at the end (both segments)
};

}  // namespace lynxstack::ocp
