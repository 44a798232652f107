# opensim::demos — the ten thesis demos, their registry, and the render job; and the
# `opensim` program. Each demo is one file; registry.cpp lists them.
find_package(CLI11 REQUIRED)

file(GLOB demo_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM demo_sources ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)

add_library(opensim_demos ${demo_sources})
add_library(opensim::demos ALIAS opensim_demos)
target_include_directories(opensim_demos PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(opensim_demos PUBLIC opensim::render opensim::scenes opensim::io opensim::analysis opensim::sim CLI11::CLI11
                      PRIVATE opensim_warnings)
target_compile_definitions(opensim_demos PRIVATE
  OPENSIM_SOURCE_ASSETS="${PROJECT_SOURCE_DIR}/assets"
  OPENSIM_SOURCE_SHADERS="${PROJECT_SOURCE_DIR}/shaders"
  OPENSIM_SOURCE_SCENES="${PROJECT_SOURCE_DIR}/scenes")

add_executable(opensim main.cpp)
target_link_libraries(opensim PRIVATE opensim::demos opensim_warnings)
