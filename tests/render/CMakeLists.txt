pkg_check_modules(RENDER_TEST_FFMPEG REQUIRED IMPORTED_TARGET libavformat libavcodec libswscale libavutil)

# Renders frames into an MP4 until SIGINT/SIGTERM, like the program's frame loop; the
# interrupt tests run it as a child process.
add_executable(opensim_render_interrupt_probe interrupt_probe.cpp)
target_link_libraries(opensim_render_interrupt_probe PRIVATE opensim::render opensim_warnings)
target_compile_definitions(opensim_render_interrupt_probe PRIVATE
  OPENSIM_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders")

add_executable(opensim_render_tests
  context_test.cpp
  draw_test.cpp
  errors_test.cpp
  frame_pipeline_test.cpp
  interrupt_test.cpp
  mp4_test.cpp
  sprite_splat_test.cpp
  test_scenes.cpp
  video_decode.cpp
)
target_link_libraries(opensim_render_tests PRIVATE opensim::render PkgConfig::RENDER_TEST_FFMPEG
                      GTest::gtest_main opensim_warnings)
target_compile_definitions(opensim_render_tests PRIVATE
  OPENSIM_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders"
  OPENSIM_GOLDEN_THRESHOLDS="${PROJECT_SOURCE_DIR}/tests/golden/thresholds.txt"
  OPENSIM_INTERRUPT_PROBE="$<TARGET_FILE:opensim_render_interrupt_probe>")
add_dependencies(opensim_render_tests opensim_render_interrupt_probe)
gtest_discover_tests(opensim_render_tests DISCOVERY_TIMEOUT 60)

# The GL backends; with OSMesa built too, every demo's golden stills through EGL and OSMesa,
# compared byte for byte (the stills are planned as tests/golden plans them).
if(TARGET opensim_demos)
  add_executable(opensim_backend_tests
    backend_test.cpp
    ${PROJECT_SOURCE_DIR}/tests/golden/golden_config.cpp
    ${PROJECT_SOURCE_DIR}/tests/golden/golden_env.cpp
    ${PROJECT_SOURCE_DIR}/tests/golden/golden_stills.cpp)
  target_link_libraries(opensim_backend_tests PRIVATE opensim::app GTest::gtest_main
                        opensim_warnings)
  target_compile_definitions(opensim_backend_tests PRIVATE
    OPENSIM_GOLDEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}/tests/golden"
    OPENSIM_GOLDEN_FAILURES_DIR="${CMAKE_CURRENT_BINARY_DIR}/golden-failures"
    $<$<TARGET_EXISTS:PkgConfig::OSMESA>:OPENSIM_TEST_OSMESA>)
  gtest_discover_tests(opensim_backend_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endif()
