# cmake -DSOURCE_DIR=... -DOUTPUT=... -DVERSION=x.y.z [-DCOMMIT=...] -P write_version.cmake
# Writes version.h; rewrites it only when the commit changed, so nothing recompiles otherwise.
set(OPENSIM_COMMIT "${COMMIT}")
if(NOT OPENSIM_COMMIT)
  find_package(Git QUIET)
  if(GIT_FOUND)
    execute_process(COMMAND "${GIT_EXECUTABLE}" describe --always --dirty --abbrev=12
                    WORKING_DIRECTORY "${SOURCE_DIR}" OUTPUT_VARIABLE OPENSIM_COMMIT
                    OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE status)
    if(NOT status EQUAL 0)
      set(OPENSIM_COMMIT "")
    endif()
  endif()
endif()
if(NOT OPENSIM_COMMIT)
  set(OPENSIM_COMMIT "unknown")
endif()
set(OPENSIM_VERSION "${VERSION}")
string(REPLACE "." ";" parts "${VERSION}")
list(GET parts 0 OPENSIM_VERSION_MAJOR)
list(GET parts 1 OPENSIM_VERSION_MINOR)
list(GET parts 2 OPENSIM_VERSION_PATCH)
configure_file("${CMAKE_CURRENT_LIST_DIR}/version.h.in" "${OUTPUT}" @ONLY)
