# opensim::scenes — the scene format (TOML via toml++, expressions via muParser): its schema,
# the validating reader, the kinds of sets/forces/colliders, and the loader that builds a
# sim::Simulation from a scene file.
pkg_check_modules(TOMLPLUSPLUS REQUIRED IMPORTED_TARGET tomlplusplus)
pkg_check_modules(MUPARSER REQUIRED IMPORTED_TARGET muparser)

add_library(opensim_scenes diagnostics.cpp reader.cpp schema.cpp kinds.cpp emitters.cpp events.cpp
  expression_force.cpp scene.cpp toml_text.cpp)
add_library(opensim::scenes ALIAS opensim_scenes)
target_sources(opensim_scenes PRIVATE merges.cpp)
target_include_directories(opensim_scenes PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(opensim_scenes PUBLIC opensim::io opensim::sim PkgConfig::TOMLPLUSPLUS PkgConfig::MUPARSER
                      PRIVATE $<BUILD_INTERFACE:opensim_warnings>)
# The program never writes TOML, and toml++ 3.3's formatter has UB (a negative log10 converted
# to size_t for a float below 1: fuzz/corpus/toml_scene/tomlpp_formatter_float_to_unsigned):
# printing a node through toml++ does not compile here; format values with formatNumber.
target_compile_definitions(opensim_scenes PUBLIC TOML_ENABLE_FORMATTERS=0)
opensim_install_layer(opensim_scenes scene NAME scenes LAYERS io sim
  FIND "opensim_find_pkg(TOMLPLUSPLUS tomlplusplus)" "opensim_find_pkg(MUPARSER muparser)"
  PC_REQUIRES tomlplusplus muparser)
