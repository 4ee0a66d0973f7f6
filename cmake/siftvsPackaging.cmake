# Installs the exported targets with a relocatable siftvsConfig.cmake and a version file, so that
# an external project can do find_package(siftvs REQUIRED) and link siftvs::features.
include(CMakePackageConfigHelpers)

set(SIFTVS_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/siftvs")

install(DIRECTORY include/siftvs DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT siftvsTargets
  NAMESPACE siftvs::
  FILE siftvsTargets.cmake
  DESTINATION ${SIFTVS_INSTALL_CMAKEDIR})

configure_package_config_file(cmake/siftvsConfig.cmake.in
  "${CMAKE_CURRENT_BINARY_DIR}/siftvsConfig.cmake"
  INSTALL_DESTINATION ${SIFTVS_INSTALL_CMAKEDIR})
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/siftvsConfigVersion.cmake"
  VERSION ${PROJECT_VERSION}
  COMPATIBILITY SameMinorVersion)
install(FILES
  "${CMAKE_CURRENT_BINARY_DIR}/siftvsConfig.cmake"
  "${CMAKE_CURRENT_BINARY_DIR}/siftvsConfigVersion.cmake"
  DESTINATION ${SIFTVS_INSTALL_CMAKEDIR})
