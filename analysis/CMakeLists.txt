# opensim::analysis — the accuracy report: hard cases with exact answers, work-precision
# sweeps, stability limits, and the CSV / Markdown / gnuplot output. Depends on sim only.
add_library(opensim_analysis
  cases.cpp
  files.cpp
  findings.cpp
  orbits.cpp
  report.cpp
  report_writer.cpp
  springs.cpp
  sweep.cpp
  tunnelling.cpp
)
add_library(opensim::analysis ALIAS opensim_analysis)
target_include_directories(opensim_analysis PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(opensim_analysis PUBLIC opensim::sim opensim::base PRIVATE $<BUILD_INTERFACE:opensim_warnings>)
opensim_install_layer(opensim_analysis analysis LAYERS sim base)
