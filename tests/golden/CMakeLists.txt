# Golden-image and state-hash regression tests of every demo in the registry (README.md).
if(NOT TARGET opensim_demos)
  return()
endif()
add_executable(opensim_golden_tests
  golden_check.cpp
  golden_config.cpp
  golden_env.cpp
  golden_harness_test.cpp
  golden_images_test.cpp
  golden_main.cpp
  golden_sensitivity_test.cpp
  golden_stills.cpp
  image_mutations.cpp
  state_hash_test.cpp
)
target_link_libraries(opensim_golden_tests PRIVATE opensim::app GTest::gtest opensim_warnings)
target_compile_definitions(opensim_golden_tests PRIVATE
  OPENSIM_GOLDEN_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  OPENSIM_GOLDEN_FAILURES_DIR="${CMAKE_CURRENT_BINARY_DIR}/golden-failures")
# Each test is its own process under ctest: the goldens are read-only there; updating is
# scripts/update-goldens.sh, which runs the binary once with --update.
gtest_discover_tests(opensim_golden_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120 LABELS golden)
