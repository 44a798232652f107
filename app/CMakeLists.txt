# opensim::app — the `opensim` program: main.cpp, its commands (render, compare, runs, check,
# new, scene, bench), the render job, progress, the run records, the catalogue of runs, the
# gallery page, data export and plots.
file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM app_sources ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)

add_library(opensim_app ${app_sources})
add_library(opensim::app ALIAS opensim_app)
target_include_directories(opensim_app PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(opensim_app PUBLIC opensim::demos PRIVATE $<BUILD_INTERFACE:opensim_warnings>)
find_package(SQLite3 REQUIRED)  # the catalogue of runs (catalogue.cpp)
target_link_libraries(opensim_app PRIVATE SQLite::SQLite3 $<BUILD_INTERFACE:opensim_version>)
# The gallery's Markdown (gallery.cpp): cmark-gfm, with its table extension (Debian ships the
# extensions library without a development link or header, and a .pc naming that link).
find_library(CMARK_GFM NAMES cmark-gfm REQUIRED)
find_library(CMARK_GFM_EXTENSIONS NAMES cmark-gfm-extensions libcmark-gfm-extensions.so.0.29.0.gfm.6
             REQUIRED)
target_link_libraries(opensim_app PRIVATE ${CMARK_GFM} ${CMARK_GFM_EXTENSIONS})

add_executable(opensim main.cpp)
target_link_libraries(opensim PRIVATE opensim::app opensim_version opensim_warnings)
opensim_install_layer(opensim_app app LAYERS demos FIND "find_dependency(SQLite3)")
if(OPENSIM_INSTALL)
  # The program and what it reads at run time: share/opensim/{shaders,assets,scenes,docs}.
  install(TARGETS opensim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT app)
  foreach(data shaders assets scenes docs)
    if(IS_DIRECTORY ${PROJECT_SOURCE_DIR}/${data})
      install(DIRECTORY ${PROJECT_SOURCE_DIR}/${data} DESTINATION ${OPENSIM_INSTALL_DATADIR}
              COMPONENT app)
    endif()
  endforeach()
endif()
