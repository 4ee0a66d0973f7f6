# siftvs::features: the SIFT-moment visual features, the MomentServo facade and the synthetic scene.
add_library(siftvs_features
  AlignedCorrespondences.cpp
  CorrespondenceChecks.cpp
  FeatureLineDistortion.cpp
  FeatureMeanOrientation.cpp
  FeatureMeanScale.cpp
  FeatureWeightedCentroid.cpp
  KeyPointConversion.cpp
  KeypointKinematics.cpp
  LineDistortionMoments.cpp
  LineDistortionPairsAvx2.cpp
  MomentServo.cpp
  SiftFeature.cpp
  TwistLimits.cpp
  WeightedCentroidAxis.cpp
)
add_library(siftvs::features ALIAS siftvs_features)
set_target_properties(siftvs_features PROPERTIES
  EXPORT_NAME features
  OUTPUT_NAME siftvs_features
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
  POSITION_INDEPENDENT_CODE ON)
target_include_directories(siftvs_features PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(siftvs_features SYSTEM PUBLIC ${VISP_INCLUDE_DIRS})
target_link_libraries(siftvs_features PUBLIC visp_core visp_visual_features visp_vs Eigen3::Eigen)
siftvs_set_warnings(siftvs_features)
install(TARGETS siftvs_features EXPORT siftvsTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
