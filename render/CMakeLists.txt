# opensim::render — the GL context (EGL surfaceless, or OSMesa), shaders, textures, drawing, MP4.
# OSMesa is optional (Mesa 25.1 removed it): AUTO builds it when pkg-config finds it.
set(OPENSIM_OSMESA AUTO CACHE STRING "The OSMesa GL backend beside EGL: AUTO (if found), ON, OFF")
set_property(CACHE OPENSIM_OSMESA PROPERTY STRINGS AUTO ON OFF)
set(OSMESA_FOUND FALSE)
if(OPENSIM_OSMESA STREQUAL "ON")
  pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET GLOBAL osmesa)
elseif(OPENSIM_OSMESA STREQUAL "AUTO")
  pkg_check_modules(OSMESA IMPORTED_TARGET GLOBAL osmesa)
endif()
find_package(Threads REQUIRED)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(GLEW REQUIRED IMPORTED_TARGET glew)
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavformat libavcodec libswscale libavutil)

add_library(opensim_render
  camera.cpp
  context.cpp
  context_egl.cpp
  font.cpp
  interrupt.cpp
  async_readback.cpp
  frame_pipeline.cpp
  mp4_concat.cpp
  mp4_writer.cpp
  quality.cpp
  renderer.cpp
  renderer_draw.cpp
  renderer_splat.cpp
  renderer_sprites.cpp
  renderer_text.cpp
  shader_program.cpp
  sprite_splat.cpp
  texture.cpp
  video_encoder.cpp
)
add_library(opensim::render ALIAS opensim_render)
target_include_directories(opensim_render PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
set(render_gl_pkgs PkgConfig::EGL)  # the GL 1.1 functions then come from libGL (glvnd)
set(render_pc_gl egl)
set(render_find_gl "opensim_find_pkg(EGL egl)")
if(OSMESA_FOUND)
  target_sources(opensim_render PRIVATE context_osmesa.cpp)
  target_compile_definitions(opensim_render PRIVATE OPENSIM_HAVE_OSMESA)
  # OSMesa before GLEW: GL 1.1 functions are linked directly and must resolve to libOSMesa
  # (whose entry points also serve an EGL context: both dispatch through Mesa's libglapi),
  # not to the libGL that GLEW pulls in (which needs a GLX or EGL context of glvnd's).
  list(PREPEND render_gl_pkgs PkgConfig::OSMESA)
  list(PREPEND render_pc_gl osmesa)
  list(PREPEND render_find_gl "opensim_find_pkg(OSMESA osmesa)")
endif()
if(OSMESA_FOUND)
  message(STATUS "OpenSIM GL backends: egl, osmesa")
else()
  message(STATUS "OpenSIM GL backends: egl (no OSMesa)")
endif()
target_link_libraries(opensim_render
  PUBLIC opensim::image Eigen3::Eigen
  PRIVATE ${render_gl_pkgs} PkgConfig::GLEW PkgConfig::FFMPEG Threads::Threads $<BUILD_INTERFACE:opensim_warnings>)
opensim_install_layer(opensim_render render LAYERS image
  FIND "find_dependency(Eigen3 3.4 NO_MODULE)" "find_dependency(Threads)"
       ${render_find_gl} "opensim_find_pkg(GLEW glew)"
       "opensim_find_pkg(FFMPEG libavformat libavcodec libswscale libavutil)"
  PC_REQUIRES eigen3 ${render_pc_gl} glew libavformat libavcodec libswscale libavutil PC_LIBS -pthread
  PRIVATE_HEADERS gl.h renderer_impl.h ffmpeg_util.h context_platform.h)
