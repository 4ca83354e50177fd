#include "lynxstack/ocp/point_to_point_problem.h"

#include <algorithm>
#include <string>

#include "lynxstack/core/field_check.h"

namespace lynxstack::ocp {

bool PointToPointOptions::IsValid(std::string* why) const {
  std::string trajectory_why;
  const bool trajectory_ok = trajectory.IsValid(&trajectory_why);
  FieldCheck check(why);
  check.AtLeast("lift_height_m", lift_height_m, 0.0)
      .AtLeast("approach_height_m", approach_height_m, 0.0)
      .Finite("clearance_z_m", clearance_z_m)
      .Greater("vertical_speed_m_per_s", vertical_speed_m_per_s, 0.0)
      .Greater("min_vertical_duration_s", min_vertical_duration_s, 0.0)
      .Greater("corridor_radius_m", corridor_radius_m, 0.0)
      .Greater("min_transfer_duration_s", min_transfer_duration_s, 0.0)
      .Greater("max_transfer_duration_s", max_transfer_duration_s, min_transfer_duration_s)
      .Nested("trajectory", trajectory_ok, trajectory_why);
  return check.ok();
}

void PointToPointPlan::Sample(double t_s, JointVector* q, JointVector* qd) const {
  const double t = std::clamp(t_s, t0_s, t_end_s());
  const QuinticSegment& s = t <= t_lift_s() ? lift : t <= t_hover_s() ? transfer : descent;
  const double start = t <= t_lift_s() ? t0_s : t <= t_hover_s() ? t_lift_s() : t_hover_s();
  const SegmentPoint p = s.At((t - start) / s.duration_s);
  *q = p.q.value;
  *qd = p.qd.value;
}

}  // namespace lynxstack::ocp
