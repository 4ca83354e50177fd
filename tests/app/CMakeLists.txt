# The lynxstack command, run as a user runs it: a subprocess, its stdout,
# stderr and exit code.
add_executable(cli_tests cli_test.cc trials_cli_test.cc replay_cli_test.cc)
target_link_libraries(cli_tests PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json
  lynxstack::core lynxstack_warnings)
target_compile_definitions(cli_tests PRIVATE
  LYNXSTACK_CLI="$<TARGET_FILE:lynxstack>"
  LYNXSTACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(cli_tests lynxstack)
gtest_discover_tests(cli_tests DISCOVERY_TIMEOUT 60)

# Beyond one process: the documented GNU parallel and Slurm paths.
add_test(NAME Trials.GnuParallelShardsMergeToTheUnshardedBatch
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/trials_parallel_test.sh $<TARGET_FILE:lynxstack>)
add_test(NAME Trials.SlurmArrayShardsMergeToTheUnshardedBatch
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/trials_slurm_test.sh $<TARGET_FILE:lynxstack>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(Trials.SlurmArrayShardsMergeToTheUnshardedBatch PROPERTIES
  SKIP_RETURN_CODE 77 TIMEOUT 300 RUN_SERIAL TRUE)
add_test(NAME Determinism.SameSeedSameReplayByteForByte
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/determinism_test.sh $<TARGET_FILE:lynxstack>)
set_tests_properties(Determinism.SameSeedSameReplayByteForByte PROPERTIES TIMEOUT 600)
