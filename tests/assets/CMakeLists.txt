# Assets: the committed assets/ equal the generator's output, and assimp reads the meshes as
# the demos expect (counts, welding, vertex order, uv, orientation).
pkg_check_modules(ASSETS_ASSIMP REQUIRED IMPORTED_TARGET assimp)

add_executable(opensim_assets_tests
  asset_files_test.cpp
  asset_meshes_test.cpp
  asset_textures_test.cpp
  imported_mesh.cpp
)
target_link_libraries(opensim_assets_tests PRIVATE
  opensim_assetgen PkgConfig::ASSETS_ASSIMP GTest::gtest_main opensim_warnings)
target_compile_definitions(opensim_assets_tests PRIVATE
  OPENSIM_COMMITTED_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
gtest_discover_tests(opensim_assets_tests)
