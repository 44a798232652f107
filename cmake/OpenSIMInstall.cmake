# Install and export rules: each layer calls opensim_install_layer once, and becomes a
# component of find_package(OpenSIM COMPONENTS ...) and a pkg-config module opensim-<name>.
#
# Layout: include/opensim/<folder>/*.h (consumers write <opensim/sim/particle_system.h>; the
# headers' own "sim/..." includes resolve through include/opensim), lib/, bin/opensim,
# share/opensim/{shaders,assets,scenes}, lib/cmake/OpenSIM, lib/pkgconfig.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(OPENSIM_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/OpenSIM")
set(OPENSIM_INSTALL_DATADIR "${CMAKE_INSTALL_DATADIR}/opensim")
# The build tree's <opensim/...> includes: one symlink per top folder to the source.
set(OPENSIM_BUILD_INCLUDE_DIR "${PROJECT_BINARY_DIR}/include")
file(MAKE_DIRECTORY "${OPENSIM_BUILD_INCLUDE_DIR}/opensim")
set_property(GLOBAL PROPERTY OPENSIM_COMPONENTS "")

# opensim_install_layer(<target> <folder>
#   [NAME <component>]           default: the target name without "opensim_"
#   [LAYERS <component>...]      the layers it links (loaded first by find_package)
#   [FIND <cmake code>...]       one line each, run by OpenSIMConfig.cmake to find its
#                                dependencies: find_dependency(...) or opensim_find_pkg(...)
#   [PC_REQUIRES <module>...]    pkg-config modules of those dependencies
#   [PC_LIBS <flags>...]         other link flags (e.g. -pthread)
#   [PRIVATE_HEADERS <file>...]) headers of <folder> not installed (internal)
function(opensim_install_layer target folder)
  cmake_parse_arguments(ARG "" "NAME" "LAYERS;FIND;PC_REQUIRES;PC_LIBS;PRIVATE_HEADERS" ${ARGN})
  set(name "${ARG_NAME}")
  if(NOT name)
    string(REGEX REPLACE "^opensim_" "" name "${target}")
  endif()
  set_property(GLOBAL APPEND PROPERTY OPENSIM_COMPONENTS ${name})

  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  target_include_directories(${target} INTERFACE
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/opensim>)
  # In the build tree OpenSIM::<name> adds the <opensim/...> include folder for projects that
  # add_subdirectory OpenSIM; the layers themselves keep including "sim/...".
  add_library(${target}_consumer INTERFACE)
  target_link_libraries(${target}_consumer INTERFACE ${target} opensim_version)
  target_include_directories(${target}_consumer INTERFACE ${OPENSIM_BUILD_INCLUDE_DIR})
  add_library(OpenSIM::${name} ALIAS ${target}_consumer)
  string(REGEX REPLACE "/.*" "" top "${folder}")
  if(NOT EXISTS "${OPENSIM_BUILD_INCLUDE_DIR}/opensim/${top}")
    file(CREATE_LINK "${PROJECT_SOURCE_DIR}/${top}" "${OPENSIM_BUILD_INCLUDE_DIR}/opensim/${top}"
         SYMBOLIC)
  endif()

  if(NOT OPENSIM_INSTALL)
    return()
  endif()
  file(GLOB headers RELATIVE "${PROJECT_SOURCE_DIR}/${folder}" "${PROJECT_SOURCE_DIR}/${folder}/*.h")
  if(ARG_PRIVATE_HEADERS)
    list(REMOVE_ITEM headers ${ARG_PRIVATE_HEADERS})
  endif()
  list(TRANSFORM headers PREPEND "${PROJECT_SOURCE_DIR}/${folder}/")
  install(FILES ${headers} DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/opensim/${folder}"
          COMPONENT ${name})
  install(TARGETS ${target} EXPORT OpenSIM-${name}-targets COMPONENT ${name}
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(EXPORT OpenSIM-${name}-targets NAMESPACE OpenSIM:: COMPONENT ${name}
          DESTINATION "${OPENSIM_INSTALL_CMAKEDIR}")

  # What OpenSIMConfig.cmake runs before loading this component's targets.
  set_property(GLOBAL PROPERTY OPENSIM_LAYERS_${name} ${ARG_LAYERS})
  set(deps "")
  foreach(line IN LISTS ARG_FIND)
    string(APPEND deps "${line}\n")
  endforeach()
  file(WRITE "${PROJECT_BINARY_DIR}/cmake/OpenSIM-${name}-dependencies.cmake" "${deps}")
  install(FILES "${PROJECT_BINARY_DIR}/cmake/OpenSIM-${name}-dependencies.cmake"
          DESTINATION "${OPENSIM_INSTALL_CMAKEDIR}" COMPONENT ${name})

  # pkg-config: a static library needs its dependencies on the consumer's link line, so they
  # are public requirements then; a shared one keeps them private.
  set(requires "")
  foreach(layer IN LISTS ARG_LAYERS)
    list(APPEND requires opensim-${layer})
  endforeach()
  get_target_property(type ${target} TYPE)
  if(type STREQUAL "STATIC_LIBRARY")
    list(APPEND requires ${ARG_PC_REQUIRES})
    set(requires_private "")
    set(libs_private "")
    set(libs_extra "${ARG_PC_LIBS}")
  else()
    set(requires_private "${ARG_PC_REQUIRES}")
    set(libs_private "${ARG_PC_LIBS}")
    set(libs_extra "")
  endif()
  list(JOIN requires " " PC_REQUIRES)
  list(JOIN requires_private " " PC_REQUIRES_PRIVATE)
  list(JOIN libs_private " " PC_LIBS_PRIVATE)
  list(JOIN libs_extra " " PC_LIBS_EXTRA)
  set(PC_NAME ${name})
  set(PC_LIBRARY $<TARGET_FILE_BASE_NAME:${target}>)
  file(RELATIVE_PATH PC_PREFIX_FROM_PCDIR "/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/")
  string(REGEX REPLACE "/$" "" PC_PREFIX_FROM_PCDIR "${PC_PREFIX_FROM_PCDIR}")
  configure_file("${PROJECT_SOURCE_DIR}/cmake/opensim.pc.in"
                 "${PROJECT_BINARY_DIR}/pkgconfig/opensim-${name}.pc.in" @ONLY)
  file(GENERATE OUTPUT "${PROJECT_BINARY_DIR}/pkgconfig/opensim-${name}.pc"
       INPUT "${PROJECT_BINARY_DIR}/pkgconfig/opensim-${name}.pc.in")
  install(FILES "${PROJECT_BINARY_DIR}/pkgconfig/opensim-${name}.pc"
          DESTINATION "${CMAKE_INSTALL_LIBDIR}/pkgconfig" COMPONENT ${name})
endfunction()

# The config and version files, once every layer has been added.
function(opensim_install_package)
  if(NOT OPENSIM_INSTALL)
    return()
  endif()
  get_property(components GLOBAL PROPERTY OPENSIM_COMPONENTS)
  set(OPENSIM_COMPONENTS "${components}")
  set(OPENSIM_LAYER_GRAPH "")
  foreach(name IN LISTS components)
    get_property(layers GLOBAL PROPERTY OPENSIM_LAYERS_${name})
    string(APPEND OPENSIM_LAYER_GRAPH "set(OpenSIM_${name}_LAYERS ${layers})\n")
  endforeach()
  configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/OpenSIMConfig.cmake.in"
    "${PROJECT_BINARY_DIR}/cmake/OpenSIMConfig.cmake"
    INSTALL_DESTINATION "${OPENSIM_INSTALL_CMAKEDIR}")
  # 0.x: a minor release may break the API, so only the same minor version is compatible.
  write_basic_package_version_file("${PROJECT_BINARY_DIR}/cmake/OpenSIMConfigVersion.cmake"
    VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
  install(FILES "${PROJECT_SOURCE_DIR}/LICENSE" DESTINATION "${CMAKE_INSTALL_DOCDIR}" COMPONENT sim)
  install(FILES "${PROJECT_BINARY_DIR}/cmake/OpenSIMConfig.cmake"
                "${PROJECT_BINARY_DIR}/cmake/OpenSIMConfigVersion.cmake"
          DESTINATION "${OPENSIM_INSTALL_CMAKEDIR}" COMPONENT sim)
endfunction()
