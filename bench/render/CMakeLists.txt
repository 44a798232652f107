# The bare baseline calls GL itself: OSMesa first (GL 1.1 functions) when the build has it,
# then GLEW.
pkg_check_modules(BENCH_GLEW REQUIRED IMPORTED_TARGET glew)

add_executable(opensim_render_bench
  render_bench.cpp
  bench_scenes.cpp
  bare_sprites.cpp
)
target_link_libraries(opensim_render_bench PRIVATE opensim::render $<TARGET_NAME_IF_EXISTS:PkgConfig::OSMESA>
                      PkgConfig::BENCH_GLEW benchmark::benchmark opensim_warnings)
target_compile_definitions(opensim_render_bench PRIVATE
  OPENSIM_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders")

# Frames per second against particle count (1k ... 1M) for scenes/scale/million.toml: the
# simulation, the drawing and the whole path, with the bare-GL quads and GL_POINTS beside them.
add_executable(opensim_million_bench million_bench.cpp bare_sprites.cpp)
target_link_libraries(opensim_million_bench PRIVATE opensim::demos
                      $<TARGET_NAME_IF_EXISTS:PkgConfig::OSMESA> PkgConfig::BENCH_GLEW
                      opensim_warnings)
target_compile_definitions(opensim_million_bench PRIVATE
  OPENSIM_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders"
  OPENSIM_MILLION_SCENE="${PROJECT_SOURCE_DIR}/scenes/scale/million.toml")
