# opensim::base — the lowest layer, standard library and POSIX only: the output writer that
# every final file goes through (base/output_file.h).
add_library(opensim_base
  output_file.cpp
)
add_library(opensim::base ALIAS opensim_base)
target_include_directories(opensim_base PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(opensim_base PRIVATE $<BUILD_INTERFACE:opensim_warnings>)
opensim_install_layer(opensim_base base)
