add_executable(control_tests
  arm_dynamics_test.cc
  block_memory_test.cc
  servo_test.cc
  command_guard_test.cc
  joint_path_test.cc
  match_plan_test.cc
  nudge_test.cc
  opponent_test.cc
  arm_forecast_test.cc
  arm_forecast_pursuit_test.cc
  rest_clock_test.cc
  table_visits_test.cc
  around_other_arm_test.cc
  parking_test.cc
  rebuild_test.cc
  skill_policy_test.cc
  skills_test.cc
  tower_test.cc
)
target_include_directories(control_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
# The skills and policies are tested in closed loop, on the simulator
# (skill_harness.h), so the tests link the match module that brings both.
target_link_libraries(control_tests PRIVATE lynxstack::match GTest::gtest_main lynxstack_warnings)
gtest_discover_tests(control_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
