# siftvs_add_library(<component> SOURCES ...): the library target siftvs_<component> with the alias
# siftvs::<component> (its exported name), versioned, position independent, the public include/
# directory, the project's warnings, and installed into the exported siftvsTargets.
# Its internal headers live beside its sources (src/<component>/, included as "Header.h"); the
# target siftvs_<component>_internal (build tree only, never installed) gives that directory to the
# tests, benchmarks and fuzz targets that exercise them. Every library also sees src/common (the
# helpers all share, Numeric.h) through siftvs_common_internal, privately. Each library precompiles the
# ViSP and Eigen headers its sources share (a build-time saving only: every source still includes what it uses).
function(siftvs_add_library component)
  cmake_parse_arguments(ARG "" "" "SOURCES" ${ARGN})
  set(target siftvs_${component})
  add_library(${target} ${ARG_SOURCES})
  add_library(siftvs::${component} ALIAS ${target})
  set_target_properties(${target} PROPERTIES
    EXPORT_NAME ${component}
    OUTPUT_NAME ${target}
    VERSION ${PROJECT_VERSION}
    SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
    POSITION_INDEPENDENT_CODE ON)
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # the shared internal helpers (src/common), never part of the exported interface
  target_link_libraries(${target} PRIVATE $<BUILD_INTERFACE:siftvs_common_internal>)
  add_library(${target}_internal INTERFACE)
  target_include_directories(${target}_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${target}_internal INTERFACE ${target} siftvs_common_internal)
  siftvs_set_warnings(${target})
  # ViSP's and Eigen's headers, which most of every library's sources include, parsed once per library
  target_precompile_headers(${target} PRIVATE <cmath> <string> <vector> <Eigen/Core> <visp3/core/vpColVector.h>
    <visp3/core/vpHomogeneousMatrix.h> <visp3/core/vpMatrix.h>)
  install(TARGETS ${target} EXPORT siftvsTargets
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endfunction()
