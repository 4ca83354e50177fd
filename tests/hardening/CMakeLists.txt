# Bad input and bad luck: adversarial inputs to the planners and estimators,
# and the faults the fault-injection trials play through (docs/HARDENING.md).
add_executable(hardening_tests adversarial_inputs_test.cc faults_test.cc)
target_link_libraries(hardening_tests PRIVATE lynxstack::trials GTest::gtest_main
                                              lynxstack_warnings)
gtest_discover_tests(hardening_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
