// Every options struct of ocp/: its defaults are valid, and a bad field is
// named with its value and bound.

#include <gtest/gtest.h>

#include <cmath>

#include "lynxstack/ocp/interception.h"
#include "lynxstack/ocp/planning.h"
#include "lynxstack/ocp/point_to_point.h"
#include "test_utils/options_checks.h"

namespace lynxstack::ocp {
namespace {

using lynxstack::test::ExpectDefaultsValidAndEachBadFieldNamed;
using test::BadField;
const double kNan = std::nan("");

TEST(TrajectorySettings, DefaultsValidAndEachBadFieldNamed) {
  ExpectDefaultsValidAndEachBadFieldNamed<TrajectorySettings>({
      {"samples_per_segment", [](auto& o) { o.samples_per_segment = 1; }},
      {"check_samples_per_segment", [](auto& o) { o.check_samples_per_segment = 3; }},
      {"max_refinements", [](auto& o) { o.max_refinements = -1; }},
      {"acceleration_limits", [](auto& o) { o.acceleration_limits[3] = 0.0; }},
      {"max_iterations", [](auto& o) { o.max_iterations = 0; }},
      {"tolerance", [](auto& o) { o.tolerance = kNan; }},
      {"limit_margin", [](auto& o) { o.limit_margin = -0.01; }},
      {"limit_margin", [](auto& o) { o.limit_margin = 0.5; }},
      {"effort_weight", [](auto& o) { o.effort_weight = -1e-3; }},
      {"print_level", [](auto& o) { o.print_level = -1; }},
      {"print_level", [](auto& o) { o.print_level = 13; }},
  });
}

TEST(SolverSummary, BriefReportIsOneLineWithTheOutcomeAndTheEffort) {
  SolverSummary s;
  s.status = PlanStatus::kInfeasible;
  s.message = "Ipopt: infeasible (LOCAL_INFEASIBILITY)";
  s.ipopt_status = 5;
  s.ipopt_status_name = "LOCAL_INFEASIBILITY";
  s.iterations = 31;
  s.refinements = 1;
  s.objective = 1.25;
  s.constraint_violation = 0.002;
  s.solve_time_s = 0.0042;
  EXPECT_EQ(s.BriefReport(),
            "infeasible (Ipopt LOCAL_INFEASIBILITY): 31 iterations, 1 refinements, objective 1.25, "
            "violation 0.002, 4.2 ms: Ipopt: infeasible (LOCAL_INFEASIBILITY)");
  s.status = PlanStatus::kSolved;
  s.ipopt_status_name = "SUCCESS";
  EXPECT_EQ(
      s.BriefReport(),
      "solved (Ipopt SUCCESS): 31 iterations, 1 refinements, objective 1.25, violation 0.002, "
      "4.2 ms");
  EXPECT_TRUE(s.ok());
}

TEST(InterceptionOptions, DefaultsValidAndEachBadFieldNamed) {
  ExpectDefaultsValidAndEachBadFieldNamed<InterceptionOptions>({
      {"approach_height_m", [](auto& o) { o.approach_height_m = 0.0; }},
      {"descent_duration_s", [](auto& o) { o.descent_duration_s = kNan; }},
      {"co_move_duration_s", [](auto& o) { o.co_move_duration_s = -0.1; }},
      {"corridor_radius_m", [](auto& o) { o.corridor_radius_m = 0.0; }},
      {"co_move_tolerance_m", [](auto& o) { o.co_move_tolerance_m = -1.0; }},
      {"keep_out_z_m", [](auto& o) { o.keep_out_z_m = INFINITY; }},
      {"keep_out_radius_m", [](auto& o) { o.keep_out_radius_m = 0.0; }},
      {"keep_out_falloff_m", [](auto& o) { o.keep_out_falloff_m = 0.0; }},
      {"keep_out_center_m", [](auto& o) { o.keep_out_center_m.x() = kNan; }},
      {"cold_start_retries", [](auto& o) { o.cold_start_retries = -1; }},
      {"replan_max_iterations", [](auto& o) { o.replan_max_iterations = 0; }},
      {"cold_start_max_iterations", [](auto& o) { o.cold_start_max_iterations = 0; }},
      {"approach_gripper_mm", [](auto& o) { o.approach_gripper_mm = 13.0; }},
      {"approach_gripper_mm", [](auto& o) { o.approach_gripper_mm = 31.0; }},
      {"min_approach_duration_s", [](auto& o) { o.min_approach_duration_s = 0.0; }},
      {"max_approach_duration_s", [](auto& o) { o.max_approach_duration_s = 0.1; }},
      {"trajectory.max_iterations", [](auto& o) { o.trajectory.max_iterations = 0; }},
  });
}

TEST(PointToPointOptions, DefaultsValidAndEachBadFieldNamed) {
  ExpectDefaultsValidAndEachBadFieldNamed<PointToPointOptions>({
      {"lift_height_m", [](auto& o) { o.lift_height_m = -0.01; }},
      {"approach_height_m", [](auto& o) { o.approach_height_m = kNan; }},
      {"clearance_z_m", [](auto& o) { o.clearance_z_m = kNan; }},
      {"vertical_speed_m_per_s", [](auto& o) { o.vertical_speed_m_per_s = 0.0; }},
      {"min_vertical_duration_s", [](auto& o) { o.min_vertical_duration_s = 0.0; }},
      {"corridor_radius_m", [](auto& o) { o.corridor_radius_m = 0.0; }},
      {"min_transfer_duration_s", [](auto& o) { o.min_transfer_duration_s = 0.0; }},
      {"max_transfer_duration_s",
       [](auto& o) { o.max_transfer_duration_s = o.min_transfer_duration_s; }},
      {"trajectory.tolerance", [](auto& o) { o.trajectory.tolerance = 0.0; }},
  });
}

}  // namespace
}  // namespace lynxstack::ocp
