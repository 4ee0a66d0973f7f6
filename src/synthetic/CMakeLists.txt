# siftvs::synthetic: ideal keypoints from any pose and a closed loop on vpSimulatorCamera; the
# test bench of the features, also for users who want to try a servo without images.
add_library(siftvs_synthetic
  SyntheticScene.cpp
  SyntheticServoLoop.cpp
)
add_library(siftvs::synthetic ALIAS siftvs_synthetic)
set_target_properties(siftvs_synthetic PROPERTIES
  EXPORT_NAME synthetic
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
  POSITION_INDEPENDENT_CODE ON)
target_link_libraries(siftvs_synthetic PUBLIC siftvs::features visp_robot)
siftvs_set_warnings(siftvs_synthetic)
install(TARGETS siftvs_synthetic EXPORT siftvsTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
