# opensim_sim_bench: the simulation core against plain loops over flat arrays.
add_executable(opensim_sim_bench
  plain_loops.cpp
  sim_bench.cpp
)
target_link_libraries(opensim_sim_bench PRIVATE opensim::sim benchmark::benchmark opensim_warnings)
