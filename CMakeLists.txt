cmake_minimum_required(VERSION 3.25)
project(OpenSIM VERSION 0.1.0 LANGUAGES C CXX)

# Layers, each a folder and a target; dependencies point one way:
#   demos (opensim program) -> render -> io -> sim (Eigen only)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(OPENSIM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(OPENSIM_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)

# Where the program finds shaders and assets when run from the build tree.
set(OPENSIM_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")

add_library(opensim_warnings INTERFACE)
target_compile_options(opensim_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
# GCC 12 reports false -Wrestrict positives inside libstdc++'s string concatenation (GCC PR 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(opensim_warnings INTERFACE -Wno-restrict)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)

add_subdirectory(sim)
add_subdirectory(analysis)
add_subdirectory(io)
add_subdirectory(render)
add_subdirectory(scene)
add_subdirectory(demos)
add_subdirectory(tools)

if(OPENSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(OPENSIM_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
