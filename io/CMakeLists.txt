# opensim::io — mesh files through assimp (ASE as the thesis used, OBJ, ...).
pkg_check_modules(ASSIMP REQUIRED IMPORTED_TARGET assimp)

add_library(opensim_io
  mesh_io.cpp
  vertex_order.cpp
)
add_library(opensim::io ALIAS opensim_io)
target_include_directories(opensim_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(opensim_io PUBLIC opensim::sim PRIVATE PkgConfig::ASSIMP opensim_warnings)
