# The Python module's pytest suite and the notebooks in docs/notebooks, run with the build's
# module first on PYTHONPATH.
if(NOT TARGET opensim_python)
  return()
endif()
set(python_env "PYTHONPATH=${OPENSIM_PYTHON_PACKAGE_DIR}" "OPENSIM_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
add_test(NAME python.pytest
         COMMAND ${OPENSIM_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME python.notebooks
         COMMAND ${OPENSIM_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_notebooks.py
                 ${PROJECT_SOURCE_DIR}/docs/notebooks ${CMAKE_CURRENT_BINARY_DIR}/notebooks)
set_tests_properties(python.pytest python.notebooks PROPERTIES ENVIRONMENT "${python_env}" LABELS python)
