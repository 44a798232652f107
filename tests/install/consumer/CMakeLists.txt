# A consumer of OpenSIM, built by tests/install: against an install tree (find_package) or
# the source tree (add_subdirectory, OPENSIM_SOURCE set).
cmake_minimum_required(VERSION 3.25)
project(opensim_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(OPENSIM_COMPONENTS sim CACHE STRING "Components asked of find_package(OpenSIM)")

if(OPENSIM_SOURCE)
  add_subdirectory(${OPENSIM_SOURCE} opensim EXCLUDE_FROM_ALL)
  # A project that pulls OpenSIM in does not get its tests or benchmarks.
  foreach(dev opensim_sim_tests opensim_golden_tests opensim_sim_bench)
    if(TARGET ${dev})
      message(FATAL_ERROR "add_subdirectory(OpenSIM) added the development target ${dev}")
    endif()
  endforeach()
else()
  find_package(OpenSIM 0.1 REQUIRED COMPONENTS ${OPENSIM_COMPONENTS})
  message(STATUS "OpenSIM ${OpenSIM_VERSION}: ${OPENSIM_COMPONENTS}")
endif()

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE OpenSIM::sim)
if(TARGET OpenSIM::render)
  add_executable(consumer_render render_main.cpp)
  target_link_libraries(consumer_render PRIVATE OpenSIM::render)
endif()
