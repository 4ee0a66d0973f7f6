# siftvs::perception: SIFT extraction, descriptor matching and geometric verification (OpenCV 4.6),
# producing siftvs::Correspondences for the servo; the visual memory (key views, their graph, the
# observer that localizes among them) for control::RouteFollower.
find_package(OpenCV 4 REQUIRED COMPONENTS core features2d calib3d imgproc imgcodecs)
find_package(nlohmann_json 3 REQUIRED)

siftvs_add_library(perception SOURCES
  Options.cpp
  KeyPointConversion.cpp
  ImageInput.cpp
  KeyPointRescaling.cpp
  SiftExtractor.cpp
  RatioMatcher.cpp
  GeometricVerifier.cpp
  PointGrid.cpp
  DescriptorIndex.cpp
  Reference.cpp
  GuidedMatcher.cpp
  PatchRefiner.cpp
  PatchFollower.cpp
  SiftMatcher.cpp
  SiftMatcherFollowing.cpp
  MatchObservation.cpp
  VisualMemory.cpp
  ViewLocalizer.cpp
  MemoryObserver.cpp
  GrabberObserver.cpp
  PlaneImageGrabber.cpp
)
target_include_directories(siftvs_perception SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(siftvs_perception PUBLIC
  siftvs::features siftvs::control opencv_core opencv_features2d opencv_calib3d opencv_imgproc
  PRIVATE nlohmann_json::nlohmann_json opencv_imgcodecs)
