# tools: the asset generator. Its library is shared with tests/assets, which checks that the
# committed assets/ are byte-for-byte what it writes.
add_library(opensim_assetgen STATIC
  make_assets/asset_set.cpp
  make_assets/meshes.cpp
  make_assets/mesh_files.cpp
  make_assets/procedural.cpp
  make_assets/textures_planets.cpp
  make_assets/textures_sprites.cpp
  make_assets/textures_surfaces.cpp
)
target_include_directories(opensim_assetgen PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(opensim_assetgen PUBLIC opensim::image PRIVATE opensim_warnings)

add_executable(opensim_make_assets make_assets/main.cpp)
target_link_libraries(opensim_make_assets PRIVATE opensim_assetgen opensim_warnings)
target_compile_definitions(opensim_make_assets PRIVATE
  OPENSIM_DEFAULT_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
set_target_properties(opensim_make_assets PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tools)

# `cmake --build <dir> --target make_assets` regenerates the committed assets in the source tree.
add_custom_target(make_assets
  COMMAND opensim_make_assets ${PROJECT_SOURCE_DIR}/assets
  COMMENT "Regenerating ${PROJECT_SOURCE_DIR}/assets"
  VERBATIM)
