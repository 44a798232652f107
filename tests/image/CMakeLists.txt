# opensim::image tests: the comparison tiers, FLIP and SSIM against direct evaluations,
# alternates, folders, the report, the compare command, and agreement with idiff.
find_program(OPENSIM_IDIFF idiff)  # openimageio-tools; the agreement test fails without it
if(NOT OPENSIM_IDIFF)
  set(OPENSIM_IDIFF /usr/bin/idiff)
endif()

# The compare command, built here for the tests and the standalone tool; the opensim
# program compiles the same source into opensim::app.
find_package(CLI11 REQUIRED)
add_library(opensim_compare_command STATIC ${PROJECT_SOURCE_DIR}/app/compare_command.cpp)
target_link_libraries(opensim_compare_command PUBLIC opensim::image CLI11::CLI11
                      PRIVATE opensim_warnings)

add_executable(opensim_compare compare_main.cpp)
target_link_libraries(opensim_compare PRIVATE opensim_compare_command opensim_warnings)

add_executable(opensim_image_tests
  compare_command_test.cpp
  compare_files_test.cpp
  compare_tiers_test.cpp
  fastmath_test.cpp
  flip_test.cpp
  idiff_agreement_test.cpp
  jpeg_file_test.cpp
  png_file_test.cpp
  ssim_test.cpp
)
target_link_libraries(opensim_image_tests PRIVATE opensim_compare_command GTest::gtest_main
                      opensim_warnings)
target_compile_definitions(opensim_image_tests PRIVATE
  OPENSIM_IDIFF="${OPENSIM_IDIFF}"
  OPENSIM_COMPARE_TOOL="$<TARGET_FILE:opensim_compare>"
  OPENSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(opensim_image_tests opensim_compare)
gtest_discover_tests(opensim_image_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS sanitized)
