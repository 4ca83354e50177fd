#pragma once

// Point-to-point moves between two gripper-down poses (a static pick, a
// carry to the goal, a place on the tower), as a small nonlinear program
// solved by Ipopt with the interception planner's machinery.
//
// The trajectory, from t0 (all in the robot's base frame), with the arm
// gripper-down over its start point p_s:
//   lift      [t0, t_l],  t_l = t0 + tau_l:   QuinticSegment (q0, qd0) -> (q_l, qd_l)
//   transfer  [t_l, t_h], t_h = t_l + T (T free):          (q_l, qd_l) -> (q_h, qd_h)
//   descent   [t_h, t_g], t_g = t_h + tau_d:               (q_h, qd_h) -> (q_g, 0)
// q_g is the target's configuration (inverse kinematics nearest q0), at
// rest. x = (q_l, qd_l, q_h, qd_h, T): 21 variables.
//
// Equalities: at t_l the gripper is at p_s raised to z_l = max(p_s.z +
// lift_height, clearance_z), pointing down, its fingers at the start's
// yaw; at t_h at the target raised to z_h = max(p_t.z + approach_height,
// clearance_z), pointing down, at the target's yaw (5 + 5). Sampled
// inequalities (TrajectorySettings' grid and check pass): joint position,
// velocity and acceleration limits on all three segments; during the lift
// and the descent the gripper within corridor_radius of the vertical line
// through p_s (p_t) and not below it; during the transfer the gripper and
// the wrist centre at or above clearance_z (above the tower when stacking:
// no sweeping through it). tau_l and tau_d follow from the vertical
// distances at vertical_speed (at least min_vertical_duration). Objective:
// T + effort_weight * the integral of |qdd|^2 over the three segments.
//
// Exact first derivatives (as interception.h); the Hessian per
// TrajectorySettings::hessian.
//
// Before Ipopt (closed_form_first), the closed form: at rest at the lift
// and hover points (q_l, q_h by inverse kinematics), the transfer a
// rest-to-rest quintic whose duration minimises the objective among such
// plans, or is the shortest the tightened velocity and acceleration limits
// allow, whichever is longer. It is a point of the NLP above; when it keeps
// every row on the NLP's first grid and passes the check pass (no
// constraint but those limits binds) it is the plan and Ipopt does not run. It is not the NLP's
// optimum: it stops at both points, where Ipopt's plan may pass through them moving
// (docs/BENCHMARKS.md: its cost and its durations beside Ipopt's).

#include <Eigen/Geometry>
#include <memory>
#include <string>

#include "lynxstack/core/lynx_model.h"
#include "lynxstack/ocp/planning.h"
#include "lynxstack/ocp/quintic_segment.h"

namespace lynxstack::ocp {

struct PointToPointOptions {
  double lift_height_m = 0.04;
  double approach_height_m = 0.04;
  double clearance_z_m = 0.085;  // base frame; the turntable's blocks reach 0.07
  double vertical_speed_m_per_s = 0.15;
  double min_vertical_duration_s = 0.25;
  double min_transfer_duration_s = 0.15;
  double max_transfer_duration_s = 4.0;
  double corridor_radius_m = 0.005;
  bool closed_form_first = true;
  TrajectorySettings trajectory;

  bool IsValid(std::string* why) const;
};

struct PointToPointPlan {
  double t0_s = 0.0;
  QuinticSegment lift, transfer, descent;

  double t_lift_s() const { return t0_s + lift.duration_s; }
  double t_hover_s() const { return t_lift_s() + transfer.duration_s; }
  double t_end_s() const { return t_hover_s() + descent.duration_s; }
  // Joint positions and velocities at t (clamped to [t0, t_end]; at rest at
  // the target after t_end).
  void Sample(double t_s, JointVector* q, JointVector* qd) const;
};

// The summary (status, Ipopt's code, iterations, ..., planning.h) and the
// plan; closed_form when the plan is the closed form (Ipopt did not run:
// ipopt_status -1, 0 iterations).
struct PointToPointResult : SolverSummary {
  PointToPointPlan plan;
  bool closed_form = false;
};

}  // namespace lynxstack::ocp
