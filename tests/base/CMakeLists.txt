# opensim::base tests: the output writer.
add_executable(opensim_base_tests output_file_test.cpp)
target_link_libraries(opensim_base_tests PRIVATE opensim::base GTest::gtest_main opensim_warnings)
gtest_discover_tests(opensim_base_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS sanitized)
