# Tests of the teaching features: readable text, run records, the catalogue, export, gallery.
file(GLOB teaching_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(opensim_teaching_tests ${teaching_test_sources} devtools_pipe.cpp)
find_package(ZLIB REQUIRED)  # an independent CRC for the PNG chunks
pkg_check_modules(TEACHING_TEST_FFMPEG REQUIRED IMPORTED_TARGET libavformat libavutil)
pkg_check_modules(TEACHING_ASSIMP REQUIRED IMPORTED_TARGET assimp)  # reads the exported PLYs back
target_link_libraries(opensim_teaching_tests PRIVATE opensim::app ZLIB::ZLIB PkgConfig::TEACHING_ASSIMP
                      PkgConfig::TEACHING_TEST_FFMPEG GTest::gtest_main opensim_warnings)
target_compile_definitions(opensim_teaching_tests PRIVATE
  OPENSIM_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders"
  OPENSIM_SOURCE_ASSETS="${PROJECT_SOURCE_DIR}/assets"
  OPENSIM_PROGRAM="$<TARGET_FILE:opensim>")
add_dependencies(opensim_teaching_tests opensim)
gtest_discover_tests(opensim_teaching_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
