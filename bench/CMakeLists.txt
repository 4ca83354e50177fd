find_package(benchmark REQUIRED)
find_package(orocos_kdl REQUIRED)

# FK, IK and Jacobian per call against Orocos KDL on the same DH table.
add_executable(bench_kinematics kinematics_bench.cc)
target_include_directories(bench_kinematics SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(bench_kinematics PRIVATE lynxstack::core benchmark::benchmark
  ${orocos_kdl_LIBRARIES} lynxstack_warnings)

# A 60 s match, arms idle and sweeping, at the default physics settings.
add_executable(bench_sim sim_bench.cc)
target_link_libraries(bench_sim PRIVATE lynxstack::sim benchmark::benchmark lynxstack_warnings)

# Accuracy of the turntable fit against the Cramer-Rao bound (not Google
# Benchmark: it measures errors, not time).
add_executable(bench_estimator_accuracy estimator_accuracy.cc)
target_link_libraries(bench_estimator_accuracy PRIVATE lynxstack::estimators lynxstack_warnings)

# The online tracker's Update against the offline fit of the same window.
add_executable(bench_estimator_speed estimator_speed.cc)
target_link_libraries(bench_estimator_speed PRIVATE lynxstack::estimators benchmark::benchmark
  lynxstack_warnings)
