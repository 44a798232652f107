# The baseline of bench_step.py: the same demo stepped from C++.
if(NOT TARGET opensim_python)
  return()
endif()
add_executable(opensim_step_bench step_bench.cpp)
target_link_libraries(opensim_step_bench PRIVATE opensim::app opensim_warnings)
