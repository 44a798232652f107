# opensim_teaching_bench: what a sweep costs against its slowest tile alone, and what the
# text and plots add to a frame.
add_executable(opensim_teaching_bench teaching_bench.cpp)
target_link_libraries(opensim_teaching_bench PRIVATE opensim::app opensim_warnings)
