# Replays every committed fuzz input (fuzz/corpus/<target>/: the seeds and the reproducer of
# each crash a fuzzer found) through the fuzz targets' own code, in every build of the suite.
pkg_check_modules(REPLAY_MUPARSER REQUIRED IMPORTED_TARGET muparser)

# target name, fuzz source, entry points renamed so the six fit in one program
set(replay_targets
  "png_reader\;png_reader_fuzz.cpp\;fuzzPngReader"
  "compare\;compare_fuzz.cpp\;fuzzCompare"
  "mesh_ase\;mesh_ase_fuzz.cpp\;fuzzMeshAse"
  "mesh_obj\;mesh_obj_fuzz.cpp\;fuzzMeshObj"
  "toml_scene\;toml_scene_fuzz.cpp\;fuzzTomlScene"
  "expression\;expression_fuzz.cpp\;fuzzExpression")
set(replay_sources corpus_replay_test.cpp)
foreach(entry IN LISTS replay_targets)
  list(GET entry 1 source)
  list(GET entry 2 function)
  set(path ${PROJECT_SOURCE_DIR}/fuzz/${source})
  set_source_files_properties(${path} PROPERTIES COMPILE_DEFINITIONS
    "LLVMFuzzerTestOneInput=${function};LLVMFuzzerInitialize=${function}Init;TOML_HEADER_ONLY=1")
  list(APPEND replay_sources ${path})
endforeach()

# The toml_scene target checks its text as the scene layer does (scene/toml_text.h).
add_executable(opensim_fuzz_replay_tests ${replay_sources} ${PROJECT_SOURCE_DIR}/scene/toml_text.cpp)
target_link_libraries(opensim_fuzz_replay_tests PRIVATE opensim_compare_command opensim::io
                      opensim::sim PkgConfig::REPLAY_MUPARSER GTest::gtest_main opensim_warnings)
target_compile_definitions(opensim_fuzz_replay_tests PRIVATE
  OPENSIM_FUZZ_CORPUS="${PROJECT_SOURCE_DIR}/fuzz/corpus")
gtest_discover_tests(opensim_fuzz_replay_tests PROPERTIES LABELS sanitized)
