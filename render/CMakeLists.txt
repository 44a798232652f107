# opensim::image — RGBA images, PNG files, image comparison (no GL).
add_library(opensim_image
  image/image.cpp
  image/png_text.cpp
  image/compare.cpp
  image/compare_alternates.cpp
  image/compare_filter.cpp
  image/compare_folders.cpp
  image/compare_visual.cpp
  image/flip.cpp
  image/report.cpp
  image/ssim.cpp
)
add_library(opensim::image ALIAS opensim_image)
target_include_directories(opensim_image PUBLIC ${PROJECT_SOURCE_DIR})
find_package(Threads REQUIRED)  # the FLIP map is filtered in strips on every core
target_link_libraries(opensim_image PRIVATE Threads::Threads opensim_warnings)

# opensim::render — OSMesa context, shaders, textures, drawing, MP4 (added by the renderer work).
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(GLEW REQUIRED IMPORTED_TARGET glew)
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavformat libavcodec libswscale libavutil)

add_library(opensim_render
  camera.cpp
  context.cpp
  font.cpp
  interrupt.cpp
  mp4_writer.cpp
  renderer.cpp
  renderer_draw.cpp
  renderer_sprites.cpp
  renderer_text.cpp
  shader_program.cpp
  texture.cpp
  video_encoder.cpp
)
add_library(opensim::render ALIAS opensim_render)
target_include_directories(opensim_render PUBLIC ${PROJECT_SOURCE_DIR})
# OSMesa before GLEW: GL 1.1 functions are linked directly and must resolve to libOSMesa,
# not to the libGL that GLEW pulls in (which needs an X display).
target_link_libraries(opensim_render
  PUBLIC opensim::image Eigen3::Eigen
  PRIVATE PkgConfig::OSMESA PkgConfig::GLEW PkgConfig::FFMPEG Threads::Threads opensim_warnings)
