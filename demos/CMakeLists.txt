# opensim::demos — the ten thesis demos, their registry, and the render job; and the
# `opensim` program. Each demo is one file; registry.cpp lists them.
find_package(CLI11 REQUIRED)

file(GLOB demo_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM demo_sources ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)

add_library(opensim_demos ${demo_sources})
add_library(opensim::demos ALIAS opensim_demos)
target_include_directories(opensim_demos PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(opensim_demos PUBLIC opensim::render opensim::scenes opensim::io opensim::analysis opensim::sim CLI11::CLI11
                      PRIVATE $<BUILD_INTERFACE:opensim_warnings>)
# The build tree's programs find the source's shaders and assets through this file (see
# locateDataFolder); installed ones through share/opensim. No source path is compiled in.
file(WRITE ${CMAKE_BINARY_DIR}/opensim-source-dir.txt "${PROJECT_SOURCE_DIR}\n")
find_package(SQLite3 REQUIRED)  # the catalogue of runs (catalogue.cpp)
target_link_libraries(opensim_demos PRIVATE SQLite::SQLite3 $<BUILD_INTERFACE:opensim_version>)
# The gallery's Markdown (gallery.cpp): cmark-gfm, with its table extension (Debian ships the
# extensions library without a development link or header, and a .pc naming that link).
find_library(CMARK_GFM NAMES cmark-gfm REQUIRED)
find_library(CMARK_GFM_EXTENSIONS NAMES cmark-gfm-extensions libcmark-gfm-extensions.so.0.29.0.gfm.6
             REQUIRED)
target_link_libraries(opensim_demos PRIVATE ${CMARK_GFM} ${CMARK_GFM_EXTENSIONS})

add_executable(opensim main.cpp)
target_link_libraries(opensim PRIVATE opensim::demos opensim_version opensim_warnings)
opensim_install_layer(opensim_demos demos LAYERS render scenes io analysis sim FIND "find_dependency(CLI11)" "find_dependency(SQLite3)")
if(OPENSIM_INSTALL)
  # The program and what it reads at run time: share/opensim/{shaders,assets,scenes,docs}.
  install(TARGETS opensim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT demos)
  foreach(data shaders assets scenes docs)
    if(IS_DIRECTORY ${PROJECT_SOURCE_DIR}/${data})
      install(DIRECTORY ${PROJECT_SOURCE_DIR}/${data} DESTINATION ${OPENSIM_INSTALL_DATADIR}
              COMPONENT demos)
    endif()
  endforeach()
endif()
