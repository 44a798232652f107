# opensim::demos — the ten thesis demos, their registry, and the render job; and the
# `opensim` program. Each demo is one file; registry.cpp lists them.
find_package(CLI11 REQUIRED)

file(GLOB demo_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM demo_sources ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)

add_library(opensim_demos ${demo_sources})
add_library(opensim::demos ALIAS opensim_demos)
target_include_directories(opensim_demos PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(opensim_demos PUBLIC opensim::render opensim::io opensim::analysis opensim::sim CLI11::CLI11
                      PRIVATE opensim_warnings)
find_package(SQLite3 REQUIRED)  # the catalogue of runs (catalogue.cpp)
target_link_libraries(opensim_demos PRIVATE SQLite::SQLite3)
# The gallery's Markdown (gallery.cpp): cmark-gfm, with its table extension (Debian ships the
# extensions library without a development link or header, and a .pc naming that link).
find_library(CMARK_GFM NAMES cmark-gfm REQUIRED)
find_library(CMARK_GFM_EXTENSIONS NAMES cmark-gfm-extensions libcmark-gfm-extensions.so.0.29.0.gfm.6
             REQUIRED)
target_link_libraries(opensim_demos PRIVATE ${CMARK_GFM} ${CMARK_GFM_EXTENSIONS})
set_source_files_properties(gallery.cpp PROPERTIES COMPILE_DEFINITIONS
  "OPENSIM_SOURCE_DOCS=\"${PROJECT_SOURCE_DIR}/docs\"")
target_compile_definitions(opensim_demos PRIVATE
  OPENSIM_SOURCE_ASSETS="${PROJECT_SOURCE_DIR}/assets"
  OPENSIM_SOURCE_SHADERS="${PROJECT_SOURCE_DIR}/shaders")

# The program version and source commit in run records (run_record.cpp): git describe at
# configure time, until a version header replaces it.
execute_process(COMMAND git describe --always --dirty WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE opensim_source_commit OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
set_source_files_properties(run_record.cpp PROPERTIES COMPILE_DEFINITIONS
  "OPENSIM_VERSION=\"${PROJECT_VERSION}\";OPENSIM_SOURCE_COMMIT=\"${opensim_source_commit}\"")

add_executable(opensim main.cpp)
target_link_libraries(opensim PRIVATE opensim::demos opensim_warnings)
