# opensim::image — RGBA images, PNG files, image comparison (no GL).
add_library(opensim_image
  image/image.cpp
)
add_library(opensim::image ALIAS opensim_image)
target_include_directories(opensim_image PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(opensim_image PRIVATE opensim_warnings)

# opensim::render — OSMesa context, shaders, textures, drawing, MP4 (added by the renderer work).
