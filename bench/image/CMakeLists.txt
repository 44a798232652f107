# Comparing two 1280x720 images, every tier, against idiff on the same pair in the same run.
find_program(OPENSIM_BENCH_IDIFF idiff)
if(NOT OPENSIM_BENCH_IDIFF)
  set(OPENSIM_BENCH_IDIFF /usr/bin/idiff)
endif()
add_executable(opensim_image_bench image_bench.cpp)
target_link_libraries(opensim_image_bench PRIVATE opensim::image benchmark::benchmark
                      opensim_warnings)
target_compile_definitions(opensim_image_bench PRIVATE OPENSIM_IDIFF="${OPENSIM_BENCH_IDIFF}")
