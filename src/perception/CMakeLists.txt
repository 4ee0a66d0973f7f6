# siftvs::perception: SIFT extraction, descriptor matching and geometric verification (OpenCV 4.6),
# producing siftvs::Correspondences for the servo.
find_package(OpenCV 4 REQUIRED COMPONENTS core features2d calib3d imgproc)

add_library(siftvs_perception
  Options.cpp
  ImageInput.cpp
  KeyPointRescaling.cpp
  SiftExtractor.cpp
  RatioMatcher.cpp
  GeometricVerifier.cpp
  SiftMatcher.cpp
)
add_library(siftvs::perception ALIAS siftvs_perception)
set_target_properties(siftvs_perception PROPERTIES
  EXPORT_NAME perception
  OUTPUT_NAME siftvs_perception
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
  POSITION_INDEPENDENT_CODE ON)
target_include_directories(siftvs_perception PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(siftvs_perception SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(siftvs_perception PUBLIC
  siftvs::features opencv_core opencv_features2d opencv_calib3d opencv_imgproc)
siftvs_set_warnings(siftvs_perception)
install(TARGETS siftvs_perception EXPORT siftvsTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
