# opensim::image — RGBA images, PNG files, image comparison (no GL).
add_library(opensim_image
  image.cpp
  jpeg_check.cpp
  jpeg_entropy.cpp
  png_text.cpp
  compare.cpp
  compare_alternates.cpp
  compare_filter.cpp
  compare_folders.cpp
  compare_goldens.cpp
  compare_visual.cpp
  flip.cpp
  golden_thresholds.cpp
  report.cpp
  ssim.cpp
)
add_library(opensim::image ALIAS opensim_image)
target_include_directories(opensim_image PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
find_package(Threads REQUIRED)  # the FLIP map is filtered in strips on every core
target_link_libraries(opensim_image PUBLIC opensim::base PRIVATE Threads::Threads $<BUILD_INTERFACE:opensim_warnings>)

opensim_install_layer(opensim_image image NAME image LAYERS base FIND "find_dependency(Threads)" PC_LIBS -pthread
  PRIVATE_HEADERS jpeg_check.h jpeg_entropy.h)
