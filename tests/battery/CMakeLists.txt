# The bad-input battery: the opensim program run as a child process on hostile and careless
# input (options, files, full disks, special files, signals). Each case asserts the exit
# code, "opensim:" messages, no crash, no hang, no good file lost, no half-written file.
pkg_check_modules(BATTERY_FFMPEG REQUIRED IMPORTED_TARGET libavformat libavcodec libswscale libavutil)
add_executable(opensim_battery_tests
  battery_test.cpp
  child_process.cpp
  ${PROJECT_SOURCE_DIR}/tests/render/video_decode.cpp)
target_link_libraries(opensim_battery_tests PRIVATE opensim::image PkgConfig::BATTERY_FFMPEG
                      GTest::gtest_main opensim_warnings)
target_compile_definitions(opensim_battery_tests PRIVATE
  OPENSIM_PROGRAM="$<TARGET_FILE:opensim>"
  OPENSIM_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
add_dependencies(opensim_battery_tests opensim)
gtest_discover_tests(opensim_battery_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 LABELS battery)
