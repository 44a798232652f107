# The Python module `opensim` (pybind11): scenes, the sim layer, rendering and image
# comparison for notebooks. On by default when pybind11 is found.
#
# Debian's interpreter is the one its python3-numpy, -pytest and jupyter packages serve (a
# pyenv or virtualenv python3 earlier on PATH may have none of them); -DPython_EXECUTABLE=...
# chooses another.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG QUIET)
option(OPENSIM_PYTHON "Build the Python module opensim (needs pybind11)" ${pybind11_FOUND})
if(NOT OPENSIM_PYTHON)
  return()
endif()
find_package(pybind11 CONFIG REQUIRED)

# A shared module links the static layers, so they are compiled position-independent.
set_target_properties(opensim_sim opensim_io opensim_image opensim_render opensim_analysis
                      opensim_demos PROPERTIES POSITION_INDEPENDENT_CODE ON)

pybind11_add_module(opensim_python MODULE NO_EXTRAS
  module.cpp
  arrays.cpp
  sim_bindings.cpp
  scene_bindings.cpp
  image_bindings.cpp
  python_scene.cpp
  scene.cpp
)
set_target_properties(opensim_python PROPERTIES
  OUTPUT_NAME _opensim
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/opensim)
target_link_libraries(opensim_python PRIVATE opensim::demos opensim_warnings)

# The pure-Python half of the package beside the extension, so that
# PYTHONPATH=<build>/python imports the same package the install puts in site-packages.
set(opensim_python_sources __init__.py display.py)
foreach(file IN LISTS opensim_python_sources)
  configure_file(opensim/${file} ${CMAKE_CURRENT_BINARY_DIR}/opensim/${file} COPYONLY)
endforeach()
set(OPENSIM_PYTHON_PACKAGE_DIR ${CMAKE_CURRENT_BINARY_DIR} CACHE INTERNAL
    "Folder to put on PYTHONPATH to import the build's opensim module")
set(OPENSIM_PYTHON_EXECUTABLE ${Python_EXECUTABLE} CACHE INTERNAL "The interpreter it is built for")

set(OPENSIM_PYTHON_INSTALL_DIR
    "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/site-packages"
    CACHE STRING "Where cmake --install puts the opensim package, relative to the prefix")
install(TARGETS opensim_python LIBRARY DESTINATION ${OPENSIM_PYTHON_INSTALL_DIR}/opensim)
list(TRANSFORM opensim_python_sources PREPEND opensim/)
install(FILES ${opensim_python_sources} DESTINATION ${OPENSIM_PYTHON_INSTALL_DIR}/opensim)
