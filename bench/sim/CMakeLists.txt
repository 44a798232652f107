# opensim_sim_bench: the simulation core against plain loops over flat arrays.
add_executable(opensim_sim_bench
  plain_loops.cpp
  sim_bench.cpp
)
target_link_libraries(opensim_sim_bench PRIVATE opensim::sim benchmark::benchmark opensim_warnings)
# opensim_sim_scaling_bench: threads, neighbour grids and tree codes against their baselines.
add_executable(opensim_sim_scaling_bench scaling_bench.cpp)
target_link_libraries(opensim_sim_scaling_bench PRIVATE opensim::sim benchmark::benchmark
                                                        opensim_warnings)
