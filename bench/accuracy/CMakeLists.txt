# opensim_accuracy_bench: OpenSIM's integrators against Boost.Odeint (header-only, Debian's
# libboost-dev) on the same Kepler problem: time at equal steps (RK4) and at equal error
# (Dormand-Prince), as ratios measured in the same run.
find_package(Boost 1.74 REQUIRED)
add_executable(opensim_accuracy_bench peer_odeint.cpp)
target_link_libraries(opensim_accuracy_bench PRIVATE opensim::analysis opensim::sim Boost::headers
                                                     opensim_warnings)
