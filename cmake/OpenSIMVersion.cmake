# opensim/version.h in the build's include folder: written now (so it exists at configure
# time) and again at every build (the commit may have moved); installed with the sim layer.
set(OPENSIM_COMMIT "" CACHE STRING "Source commit for --version when not a git checkout")
set(_opensim_version_args
  -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${OPENSIM_BUILD_INCLUDE_DIR}/opensim/version.h
  -DVERSION=${PROJECT_VERSION} -DCOMMIT=${OPENSIM_COMMIT}
  -P ${CMAKE_CURRENT_LIST_DIR}/write_version.cmake)
execute_process(COMMAND ${CMAKE_COMMAND} ${_opensim_version_args})
add_custom_target(opensim_version_header
  COMMAND ${CMAKE_COMMAND} ${_opensim_version_args}
  BYPRODUCTS ${OPENSIM_BUILD_INCLUDE_DIR}/opensim/version.h
  COMMENT "" VERBATIM)
# What includes <opensim/version.h> links this (it also orders the header before the compile).
add_library(opensim_version INTERFACE)
target_include_directories(opensim_version INTERFACE $<BUILD_INTERFACE:${OPENSIM_BUILD_INCLUDE_DIR}>)
add_dependencies(opensim_version opensim_version_header)
if(OPENSIM_INSTALL)
  install(FILES ${OPENSIM_BUILD_INCLUDE_DIR}/opensim/version.h
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/opensim COMPONENT sim)
endif()
