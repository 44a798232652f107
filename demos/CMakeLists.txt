# opensim::demos — the thesis demos not yet scene files (one file each), the scene demo and
# its views, the registry, parameters, drawing, error measures and solver choice.
# The `opensim` program and its commands are in app/.
find_package(CLI11 REQUIRED)  # Params parse --set values with it

file(GLOB demo_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)

add_library(opensim_demos ${demo_sources})
add_library(opensim::demos ALIAS opensim_demos)
target_include_directories(opensim_demos PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(opensim_demos PUBLIC opensim::render opensim::scenes opensim::io opensim::analysis opensim::sim CLI11::CLI11
                      PRIVATE $<BUILD_INTERFACE:opensim_warnings>)
# The build tree's programs find the source's shaders and assets through this file (see
# locateDataFolder); installed ones through share/opensim. No source path is compiled in.
file(WRITE ${CMAKE_BINARY_DIR}/opensim-source-dir.txt "${PROJECT_SOURCE_DIR}\n")
opensim_install_layer(opensim_demos demos LAYERS render scenes io analysis sim FIND "find_dependency(CLI11)")
