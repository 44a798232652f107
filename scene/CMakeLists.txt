# opensim::scenes — the scene format (TOML via toml++, expressions via muParser): its schema,
# the validating reader, the kinds of sets/forces/colliders, and the loader that builds a
# sim::Simulation from a scene file.
pkg_check_modules(TOMLPLUSPLUS REQUIRED IMPORTED_TARGET tomlplusplus)
pkg_check_modules(MUPARSER REQUIRED IMPORTED_TARGET muparser)

add_library(opensim_scenes diagnostics.cpp reader.cpp schema.cpp kinds.cpp expression_force.cpp scene.cpp)
add_library(opensim::scenes ALIAS opensim_scenes)
target_include_directories(opensim_scenes PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(opensim_scenes PUBLIC opensim::io opensim::sim PkgConfig::TOMLPLUSPLUS PkgConfig::MUPARSER
                      PRIVATE opensim_warnings)
