# libFuzzer targets (README.md here): one executable per input surface, each with a seed
# corpus in corpus/<target>/. Build with the fuzz preset; run with scripts/fuzz.sh.
find_package(CLI11 REQUIRED)
pkg_check_modules(FUZZ_MUPARSER REQUIRED IMPORTED_TARGET muparser)

add_custom_target(opensim_fuzzers)
function(opensim_add_fuzzer name)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE opensim_warnings)
  add_dependencies(opensim_fuzzers ${name})
endfunction()

opensim_add_fuzzer(fuzz_png_reader png_reader_fuzz.cpp)
target_link_libraries(fuzz_png_reader PRIVATE opensim::image)

opensim_add_fuzzer(fuzz_compare compare_fuzz.cpp ${PROJECT_SOURCE_DIR}/app/compare_command.cpp)
target_link_libraries(fuzz_compare PRIVATE opensim::image CLI11::CLI11)

# The mesh loader, one target a file type (mesh_fuzz.h): ASE runs ~1000 times faster than OBJ.
foreach(type ase obj)
  opensim_add_fuzzer(fuzz_mesh_${type} mesh_${type}_fuzz.cpp)
  target_link_libraries(fuzz_mesh_${type} PRIVATE opensim::io opensim::sim)
endforeach()

# toml++ header-only, so its parser is instrumented (same version as the shared library).
opensim_add_fuzzer(fuzz_toml_scene toml_scene_fuzz.cpp ${PROJECT_SOURCE_DIR}/scene/toml_text.cpp)
target_compile_definitions(fuzz_toml_scene PRIVATE TOML_HEADER_ONLY=1)

opensim_add_fuzzer(fuzz_expression expression_fuzz.cpp)
target_link_libraries(fuzz_expression PRIVATE PkgConfig::FUZZ_MUPARSER)
