# Physics tests of the demos: each demo's simulation (no rendering) against theory.
file(GLOB demo_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(opensim_demo_tests ${demo_test_sources})
target_link_libraries(opensim_demo_tests PRIVATE opensim::demos GTest::gtest_main opensim_warnings)
target_compile_definitions(opensim_demo_tests PRIVATE
  OPENSIM_SOURCE_ASSETS="${PROJECT_SOURCE_DIR}/assets")
gtest_discover_tests(opensim_demo_tests DISCOVERY_TIMEOUT 60)
