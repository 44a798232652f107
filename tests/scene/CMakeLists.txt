# The scene format: the reader's errors, the kinds, include/overrides/--set, the schema and
# its doc, the scene files in scenes/, and the scene commands run as a user would.
find_package(nlohmann_json REQUIRED)
add_executable(opensim_scene_tests emitters_test.cpp scene_files_test.cpp commands_test.cpp
  thesis_listing_test.cpp effects_test.cpp thesis_listing_5_2_test.cpp)
target_sources(opensim_scene_tests PRIVATE same_run_test.cpp)
target_link_libraries(opensim_scene_tests PRIVATE opensim::app opensim::scenes nlohmann_json::nlohmann_json
                      GTest::gtest_main opensim_warnings)
target_compile_definitions(opensim_scene_tests PRIVATE
  OPENSIM_PROGRAM="$<TARGET_FILE:opensim>"
  OPENSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(opensim_scene_tests opensim)
gtest_discover_tests(opensim_scene_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# The reader and the text check need the scene layer only (no GL, no demos), so they run in
# the ASan/UBSan pass too (label sanitized; the debug build preset lists this target).
add_executable(opensim_scene_reader_tests reader_test.cpp toml_text_test.cpp)
target_sources(opensim_scene_reader_tests PRIVATE components_test.cpp)
target_link_libraries(opensim_scene_reader_tests PRIVATE opensim::scenes GTest::gtest_main
                      opensim_warnings)
target_compile_definitions(opensim_scene_reader_tests PRIVATE
  OPENSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(opensim_scene_reader_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS sanitized)
