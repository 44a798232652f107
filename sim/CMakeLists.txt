# opensim::sim — the simulation core: particles, forces, integrators, collisions, voxel
# grids, meshes and spring systems. Eigen only: no GL, no files.
add_library(opensim_sim
  barnes_hut.cpp
  behaviour.cpp
  boids.cpp
  collision.cpp
  curl_noise.cpp
  dormand_prince.cpp
  emitter.cpp
  force.cpp
  force_jacobians.cpp
  forces.cpp
  gas.cpp
  implicit_euler.cpp
  integrator.cpp
  mesh.cpp
  neighbour_grid.cpp
  ode_solver.cpp
  particle_system.cpp
  random.cpp
  simulation.cpp
  spring.cpp
  spring_system.cpp
  task_pool.cpp
  voxel_fields.cpp
)
add_library(opensim::sim ALIAS opensim_sim)
target_include_directories(opensim_sim PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
find_package(Threads REQUIRED)  # the task pool (sim/task_pool.h)
target_link_libraries(opensim_sim PUBLIC Eigen3::Eigen Threads::Threads PRIVATE $<BUILD_INTERFACE:opensim_warnings>)
opensim_install_layer(opensim_sim sim FIND "find_dependency(Eigen3 3.4 NO_MODULE)" "find_dependency(Threads)"
  PC_REQUIRES eigen3 PC_LIBS -pthread)
# The random numbers must be the same bits everywhere: no fused multiply-add contraction.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(random.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
endif()
