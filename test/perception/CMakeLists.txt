# Tests of siftvs::perception (and of the OpenCV keypoint conversion in siftvs::features).
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc features2d calib3d)

add_library(siftvs_perception_testing STATIC SyntheticImages.cpp)
target_link_libraries(siftvs_perception_testing PUBLIC siftvs_perception_internal opencv_core opencv_imgproc)
siftvs_set_warnings(siftvs_perception_testing)

siftvs_add_gtest(test_perception_keypoint_conversion
  SOURCES test_keypoint_conversion.cpp
  LIBS siftvs_perception_internal opencv_core
  PROPERTIES LABELS perception)
siftvs_add_gtest(test_perception_components
  SOURCES test_perception_components.cpp
  LIBS siftvs_perception_testing
  PROPERTIES LABELS perception)
siftvs_add_gtest(test_perception_sift_matcher
  SOURCES test_sift_matcher.cpp
  LIBS siftvs_perception_testing opencv_calib3d
  PROPERTIES LABELS perception)
siftvs_add_gtest(test_perception_tracking
  SOURCES test_tracking.cpp
  LIBS siftvs_perception_testing
  PROPERTIES LABELS perception)
siftvs_add_gtest(test_patch_follower
  SOURCES test_patch_follower.cpp
  LIBS siftvs_perception_internal
  PROPERTIES LABELS perception)
siftvs_add_gtest(test_perception_following
  SOURCES test_following.cpp
  LIBS siftvs_perception_testing siftvs::experiments
  PROPERTIES LABELS perception)
find_package(Threads REQUIRED)
siftvs_add_gtest(test_perception_reference
  SOURCES test_reference.cpp
  LIBS siftvs_perception_testing Threads::Threads
  PROPERTIES LABELS perception)
siftvs_add_gtest(test_perception_search
  SOURCES test_perception_search.cpp
  LIBS siftvs_perception_testing
  PROPERTIES LABELS perception)
siftvs_add_gtest(test_patch_refiner
  SOURCES test_patch_refiner.cpp
  LIBS siftvs_perception_testing opencv_features2d
  PROPERTIES LABELS perception)
find_package(OpenCV 4 REQUIRED COMPONENTS imgcodecs)
siftvs_add_gtest(test_visual_memory
  SOURCES test_visual_memory.cpp
  LIBS siftvs_perception_testing opencv_imgcodecs
  PROPERTIES LABELS perception)
siftvs_add_gtest(test_grabber_observer
  SOURCES test_grabber_observer.cpp
  LIBS siftvs_perception_testing
  PROPERTIES LABELS perception)
siftvs_add_gtest(test_visp_closed_loop
  SOURCES test_visp_closed_loop.cpp
  LIBS siftvs_perception_testing
  PROPERTIES LABELS "perception;closed_loop")
siftvs_add_gtest(test_perception_sparse_reference
  SOURCES test_sparse_reference.cpp
  LIBS siftvs_perception_testing
  PROPERTIES LABELS perception)
