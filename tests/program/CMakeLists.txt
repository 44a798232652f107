# End-to-end tests of the opensim program, run as a child process like a user would.
pkg_check_modules(PROGRAM_TEST_FFMPEG REQUIRED IMPORTED_TARGET libavformat libavcodec libswscale libavutil)
add_executable(opensim_program_tests
  program_test.cpp
  ${PROJECT_SOURCE_DIR}/tests/render/video_decode.cpp)
target_link_libraries(opensim_program_tests PRIVATE opensim::app PkgConfig::PROGRAM_TEST_FFMPEG
                      GTest::gtest_main opensim_warnings)
target_compile_definitions(opensim_program_tests PRIVATE OPENSIM_PROGRAM="$<TARGET_FILE:opensim>")
add_dependencies(opensim_program_tests opensim)
gtest_discover_tests(opensim_program_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
