set(SIFTVS_FEATURE_TESTS
  test_keypoint_kinematics
  test_weighted_centroid
  test_line_distortion
  test_line_distortion_pairs
  test_line_distortion_pair_selection
  test_line_distortion_pair_count
  test_mean_scale
  test_mean_orientation
  test_moment_servo
  test_vpservo_integration
  test_synthetic_scene
  test_twist_limits
  test_allocations
  test_exception
  test_enum_names
  test_scale_depth
  test_outlier_rejection
  test_correspondence_checks
)
# the tests of the library's internals (headers in src/features, through siftvs_features_internal)
set(SIFTVS_FEATURE_INTERNAL_TESTS
  test_keypoint_kinematics
  test_line_distortion
  test_line_distortion_pairs
  test_line_distortion_pair_selection
  test_line_distortion_pair_count
  test_mean_orientation
  test_synthetic_scene
  test_scale_depth
  test_outlier_rejection
  test_correspondence_checks
)
foreach(t IN LISTS SIFTVS_FEATURE_TESTS)
  set(features siftvs::features)
  if(t IN_LIST SIFTVS_FEATURE_INTERNAL_TESTS)
    set(features siftvs_features_internal)
  endif()
  siftvs_add_gtest(${t} SOURCES ${t}.cpp LIBS ${features} siftvs::synthetic siftvs::control)
endforeach()
