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
if(NOT TARGET opensim_demos)
  message(STATUS "opensim Python module: skipped (it needs the demos layer)")
  return()
endif()
find_package(pybind11 CONFIG REQUIRED)

# A shared module links the static layers, so they (every project library it links,
# directly or not) are compiled position-independent.
function(opensim_position_independent target)
  get_target_property(real ${target} ALIASED_TARGET)
  if(real)
    set(target ${real})
  endif()
  get_target_property(imported ${target} IMPORTED)
  get_property(done GLOBAL PROPERTY opensim_pic_done)
  if(imported OR target IN_LIST done)
    return()
  endif()
  set_property(GLOBAL APPEND PROPERTY opensim_pic_done ${target})
  get_target_property(type ${target} TYPE)
  if(type STREQUAL "STATIC_LIBRARY" OR type STREQUAL "OBJECT_LIBRARY")
    set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  endif()
  foreach(property LINK_LIBRARIES INTERFACE_LINK_LIBRARIES)
    get_target_property(libraries ${target} ${property})
    foreach(library IN LISTS libraries)
      if(TARGET ${library})
        opensim_position_independent(${library})
      endif()
    endforeach()
  endforeach()
endfunction()
opensim_position_independent(opensim_app)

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
target_link_libraries(opensim_python PRIVATE opensim::app opensim_warnings)
# Calls inside the module bind to its own functions (no PLT indirection, as in the program),
# and its C++ symbols cannot clash with another extension's.
target_link_options(opensim_python PRIVATE -Wl,-Bsymbolic)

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
