# opensim_analysis_tests: the new integrators (sim/) and the hard cases of the accuracy report
# (analysis/), asserted against theory. Long sweeps belong to `opensim bench accuracy`.
add_executable(opensim_analysis_tests
  dormand_prince_test.cpp
  hard_cases_test.cpp
  implicit_euler_test.cpp
  stability_test.cpp
  sweep_test.cpp
)
target_link_libraries(opensim_analysis_tests PRIVATE opensim::analysis opensim::sim GTest::gtest_main
                                                     opensim_warnings)
gtest_discover_tests(opensim_analysis_tests PROPERTIES LABELS sanitized)
