# opensim::io — mesh files through assimp (ASE as the thesis used, OBJ, ...).
pkg_check_modules(ASSIMP REQUIRED IMPORTED_TARGET assimp)

add_library(opensim_io
  ase_structure.cpp
  mesh_io.cpp
  vertex_order.cpp
)
add_library(opensim::io ALIAS opensim_io)
target_include_directories(opensim_io PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(opensim_io PUBLIC opensim::sim PRIVATE PkgConfig::ASSIMP $<BUILD_INTERFACE:opensim_warnings>)
opensim_install_layer(opensim_io io LAYERS sim FIND "opensim_find_pkg(ASSIMP assimp)" PC_REQUIRES assimp)
