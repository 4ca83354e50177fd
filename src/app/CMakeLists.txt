# The lynxstack command: a thin main() with git-style subcommands, one file
# each. Each parses its flags, calls the library, prints, and maps failures to
# an exit code (0 ok, 1 runtime failure, 2 bad usage or bad input).
add_executable(lynxstack
  main.cc
  kin_command.cc
  score_command.cc
  world_command.cc
  sim_command.cc
  match_command.cc
  bench_match.cc
  trials_command.cc
  calibrate_command.cc
  synthlog_command.cc
  bench_command.cc
  json_output.cc
  score_report.cc
)
target_link_libraries(lynxstack PRIVATE
  lynxstack::core lynxstack::sim lynxstack::estimators lynxstack::ocp lynxstack::control lynxstack::trials CLI11::CLI11 nlohmann_json::nlohmann_json lynxstack_warnings)
install(TARGETS lynxstack RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
