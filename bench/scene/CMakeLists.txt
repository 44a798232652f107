# opensim_scene_bench: what a scene file costs: loading it against rendering its first second,
# and the scene's stepping against the same simulation written in C++ (interleaved rounds).
add_executable(opensim_scene_bench scene_bench.cpp)
target_link_libraries(opensim_scene_bench PRIVATE opensim::app opensim_warnings)
