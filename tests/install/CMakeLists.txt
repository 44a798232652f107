# The install tree and the ways a project consumes OpenSIM, each a ctest test running
# install_test.sh STEP. `install` (a fixture) installs this build tree into a temporary
# prefix; the rest use it. Label: install.
if(NOT OPENSIM_INSTALL OR NOT TARGET opensim)
  return()
endif()
set(work ${CMAKE_CURRENT_BINARY_DIR}/work)
set(script ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh)
function(opensim_install_test step)
  add_test(NAME install.${step}
           COMMAND ${script} ${step} ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} ${work})
  set_tests_properties(install.${step} PROPERTIES LABELS install TIMEOUT 600 ${ARGN}
    ENVIRONMENT "CXX=${CMAKE_CXX_COMPILER};CMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}")
endfunction()
opensim_install_test(install FIXTURES_SETUP opensim_prefix)
foreach(step find-package sim-without-gl pkg-config program-elsewhere)
  opensim_install_test(${step} FIXTURES_REQUIRED opensim_prefix)
endforeach()
# These compile layers in a folder of their own: the first run takes minutes.
opensim_install_test(add-subdirectory TIMEOUT 1800)
opensim_install_test(sim-only TIMEOUT 1800)
opensim_install_test(no-osmesa TIMEOUT 1800)
