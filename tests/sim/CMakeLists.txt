# opensim_sim_tests: the simulation core (sim/) and mesh loading (io/).
add_executable(opensim_sim_tests
  barnes_hut_test.cpp
  boids_test.cpp
  collision_test.cpp
  curl_noise_test.cpp
  emitter_test.cpp
  impact_test.cpp
  forces_test.cpp
  gas_test.cpp
  integrator_convergence_test.cpp
  integrator_test.cpp
  mesh_io_test.cpp
  mesh_test.cpp
  neighbour_grid_test.cpp
  random_test.cpp
  simulation_test.cpp
  task_pool_test.cpp
  voxel_grid_test.cpp
)
target_link_libraries(opensim_sim_tests PRIVATE opensim::sim opensim::io GTest::gtest_main
                                                opensim_warnings)
target_compile_definitions(opensim_sim_tests PRIVATE
  OPENSIM_SIM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(opensim_sim_tests PROPERTIES LABELS sanitized)
