# Chunked renders, checkpoints, concat and the job planner (demos/chunks.h, demos/checkpoint.h,
# demos/plan_command.h), run for real: GNU parallel over two local workers and a one-node
# Slurm cluster the test starts and stops. Labelled `distributed`; seconds each.
pkg_check_modules(DISTRIBUTED_TEST_FFMPEG REQUIRED IMPORTED_TARGET libavformat libavcodec libswscale libavutil)
add_executable(opensim_distributed_tests
  checkpoint_test.cpp
  chunks_test.cpp
  plan_test.cpp
  ${PROJECT_SOURCE_DIR}/tests/render/video_decode.cpp)
target_link_libraries(opensim_distributed_tests PRIVATE opensim::app PkgConfig::DISTRIBUTED_TEST_FFMPEG
                      GTest::gtest_main opensim_warnings)
target_compile_definitions(opensim_distributed_tests PRIVATE OPENSIM_PROGRAM="$<TARGET_FILE:opensim>"
  OPENSIM_DISTRIBUTED_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
add_dependencies(opensim_distributed_tests opensim)
gtest_discover_tests(opensim_distributed_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 300 LABELS distributed)
