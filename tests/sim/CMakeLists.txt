find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET_F64_TESTS REQUIRED IMPORTED_TARGET bullet-float64)

# The physical validation of the simulator. Some tests reach the internals
# (sim/lynx_multibody.h to place the arm directly, sim/bullet_world.h,
# sim/box_cylinder_collision.h).
add_executable(sim_tests
  joint_controller_test.cc
  lynx_multibody_test.cc
  bullet_world_test.cc
  box_cylinder_collision_test.cc
  course_sim_test.cc
  physical_validation_test.cc
  options_test.cc
)
target_include_directories(sim_tests PRIVATE ${PROJECT_SOURCE_DIR}/sim ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(sim_tests PRIVATE lynxstack::sim PkgConfig::BULLET_F64_TESTS
  GTest::gtest_main nlohmann_json::nlohmann_json lynxstack_warnings)
gtest_discover_tests(sim_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
