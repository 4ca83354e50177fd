#include "lynxstack/ocp/interception_problem.h"

#include <algorithm>
#include <string>

#include "lynxstack/core/field_check.h"

namespace lynxstack::ocp {

bool InterceptionOptions::IsValid(std::string* why) const {
  std::string trajectory_why;
  const bool trajectory_ok = trajectory.IsValid(&trajectory_why);
  FieldCheck check(why);
  check.Greater("approach_height_m", approach_height_m, 0.0)
      .Greater("descent_duration_s", descent_duration_s, 0.0)
      .AtLeast("co_move_duration_s", co_move_duration_s, 0.0)
      .Greater("corridor_radius_m", corridor_radius_m, 0.0)
      .Greater("co_move_tolerance_m", co_move_tolerance_m, 0.0)
      .Finite("keep_out_z_m", keep_out_z_m)
      .Greater("keep_out_radius_m", keep_out_radius_m, 0.0)
      .Greater("keep_out_falloff_m", keep_out_falloff_m, 0.0)
      .That(keep_out_center_m.allFinite(), "keep_out_center_m: must be finite")
      .AtLeast("cold_start_retries", cold_start_retries, 0)
      .AtLeast("replan_max_iterations", replan_max_iterations, 1)
      .AtLeast("cold_start_max_iterations", cold_start_max_iterations, 1)
      // The open fingers 2 mm clear of the block at least.
      .AtLeast("approach_gripper_mm", approach_gripper_mm, 13.5)
      .AtMost("approach_gripper_mm", approach_gripper_mm, 30.0)
      .Greater("min_approach_duration_s", min_approach_duration_s, 0.0)
      .Greater("max_approach_duration_s", max_approach_duration_s, min_approach_duration_s)
      .Nested("trajectory", trajectory_ok, trajectory_why);
  return check.ok();
}

void InterceptionPlan::Sample(double t_s, JointVector* q, JointVector* qd) const {
  const double t = std::clamp(t_s, t0_s, t_end_s());
  if (t <= t_approach_s()) {
    const SegmentPoint p = approach.At((t - t0_s) / approach.duration_s);
    *q = p.q.value;
    *qd = p.qd.value;
  } else if (t <= t_grasp_s()) {
    const SegmentPoint p = descent.At((t - t_approach_s()) / descent.duration_s);
    *q = p.q.value;
    *qd = p.qd.value;
  } else {
    *q = descent.q1 + descent.v1 * (t - t_grasp_s());
    *qd = descent.v1;
  }
}

}  // namespace lynxstack::ocp
