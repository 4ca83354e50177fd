# Fuzz targets, one per parser lynxstack reads (docs/HARDENING.md). Each
# fuzz_<name>.cc defines LLVMFuzzerTestOneInput; corpus/<name>/ holds its
# checked-in seed corpus, and every crash or hang found becomes a file there
# (and a named regression test where it says more).
#
# LYNXSTACK_BUILD_FUZZERS=ON (clang; scripts/fuzz.sh build makes
# build-fuzz/): each target links libFuzzer, as fuzz_<name>.
# Otherwise (the ordinary build): each links corpus_replay_main.cc instead, as
# fuzz_<name>_corpus, and FuzzCorpus.<name> runs it over its corpus; and
# Fuzz.<name> runs build-fuzz's fuzzer for a bounded time from that corpus
# (scripts/fuzz.sh run; skipped with 77 when build-fuzz/ was not built).
set(LYNXSTACK_FUZZ_TARGETS
  sensing_log=lynxstack::estimators
  state_json=lynxstack::core
  replay=lynxstack_commands
  trials_csv=lynxstack::trials
  trials_settings=lynxstack::trials
  command_line=lynxstack_commands
  team_request=lynxstack::team)

if(LYNXSTACK_BUILD_FUZZERS)
  add_custom_target(fuzzers)
endif()
foreach(entry ${LYNXSTACK_FUZZ_TARGETS})
  string(REPLACE "=" ";" parts ${entry})
  list(GET parts 0 name)
  list(GET parts 1 library)
  if(LYNXSTACK_BUILD_FUZZERS)
    add_executable(fuzz_${name} fuzz_${name}.cc)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    add_dependencies(fuzzers fuzz_${name})
    set(target fuzz_${name})
  else()
    add_executable(fuzz_${name}_corpus fuzz_${name}.cc corpus_replay_main.cc)
    set(target fuzz_${name}_corpus)
    add_test(NAME FuzzCorpus.${name}
             COMMAND ${target} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
    add_test(NAME Fuzz.${name}
             COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/fuzz.sh run ${name})
    set_tests_properties(Fuzz.${name} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
  endif()
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${target} PRIVATE ${library} lynxstack_warnings)
endforeach()
