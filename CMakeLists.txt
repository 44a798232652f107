cmake_minimum_required(VERSION 3.25)
project(OpenSIM VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Particle systems from the thesis, simulated and rendered off-screen")

# Layers, each a folder and a target; dependencies point one way:
#   python -> app (the opensim program) -> demos -> scene -> io -> sim (Eigen only)
#   demos -> render -> image -> base (output files, std + POSIX); demos -> analysis -> sim, base
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# The core alone: sim/ (and analysis/, which needs nothing more) with Eigen and nothing else.
option(OPENSIM_SIM_ONLY "Build only the Eigen-only layers (no GL, FFmpeg, assimp, CLI11)" OFF)
# Tests and benchmarks only when OpenSIM is the project being built, not when a consumer
# pulls it in with add_subdirectory or FetchContent.
set(_opensim_dev ${PROJECT_IS_TOP_LEVEL})
if(OPENSIM_SIM_ONLY)
  set(_opensim_dev OFF)  # the suites link the GL and mesh layers
endif()
option(OPENSIM_BUILD_TESTS "Build the GoogleTest suite" ${_opensim_dev})
option(OPENSIM_BUILD_BENCHMARKS "Build the Google Benchmark programs" ${_opensim_dev})
option(OPENSIM_INSTALL "Add install rules, the CMake package and pkg-config files" ${PROJECT_IS_TOP_LEVEL})
option(OPENSIM_FUZZ "Build the libFuzzer targets in fuzz/ (clang; instruments every library)" OFF)
if(OPENSIM_FUZZ)
  include(fuzz/instrument.cmake)
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(OpenSIMInstall)
include(OpenSIMVersion)

add_library(opensim_warnings INTERFACE)
target_compile_options(opensim_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
# GCC 12 reports false -Wrestrict positives inside libstdc++'s string concatenation (GCC PR 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(opensim_warnings INTERFACE -Wno-restrict)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

add_subdirectory(base)
add_subdirectory(sim)
add_subdirectory(analysis)
if(NOT OPENSIM_SIM_ONLY)
  find_package(PkgConfig REQUIRED)
  add_subdirectory(io)
  add_subdirectory(image)
  add_subdirectory(render)
  add_subdirectory(scene)
  add_subdirectory(demos)
  add_subdirectory(app)
  add_subdirectory(tools)
  add_subdirectory(python)  # the opensim Python module (OPENSIM_PYTHON)
endif()
opensim_install_package()

if(OPENSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(OPENSIM_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(OPENSIM_FUZZ)
  add_subdirectory(fuzz)
endif()
