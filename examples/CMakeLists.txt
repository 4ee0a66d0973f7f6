# In-tree build of the examples. CI also builds each one as an external project against the
# installed package (scripts/test.sh), which is how a user consumes siftvs.
add_subdirectory(servo_with_vpservo)
add_subdirectory(compare_with_point_ibvs)
if(TARGET siftvs::perception)
  add_subdirectory(servo_across_views)
  add_subdirectory(servo_on_visp_robot)
endif()
if(TARGET siftvs::experiments)
  add_subdirectory(pick_then_place)
endif()
if(SIFTVS_BUILD_TESTS)
  add_test(NAME example.servo_with_vpservo COMMAND servo_with_vpservo)
  add_test(NAME example.compare_with_point_ibvs COMMAND compare_with_point_ibvs)
  if(TARGET servo_across_views)
    add_test(NAME example.servo_across_views COMMAND servo_across_views "${CMAKE_CURRENT_BINARY_DIR}/servo_across_views_teach")
    set_tests_properties(example.servo_across_views PROPERTIES LABELS closed_loop)
  endif()
  if(TARGET pick_then_place)
    add_test(NAME example.pick_then_place COMMAND pick_then_place --starts 3)
    # a goal no view has is refused before anything moves: exit status 2, one line naming the labels there are
    add_test(NAME example.pick_then_place_unknown_label
      COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:pick_then_place> "-DARGS=--then;mug"
              "-DEXPECT=no goal view is labelled 'mug' \\(the labels are: package, book\\); run with --help"
              -P ${CMAKE_CURRENT_SOURCE_DIR}/check_refused.cmake)
    # under the Debug preset's AddressSanitizer, Mesa's own per-context leaks are ignored, as for the sim tests
    # bad numbers and unknown options likewise, each in one line
    foreach(_bad "--starts;5abc|--starts must be a whole number from 1 to 100000, got '5abc'"
                 "--seed;-1|--seed must be a whole number from 0 to 4294967295, got '-1'"
                 "--foo;1|unknown option --foo")
      string(REPLACE "|" ";" _parts "${_bad}")
      list(POP_BACK _parts _expect)
      string(REGEX REPLACE "[^a-z0-9]+" "_" _name "${_parts}")
      add_test(NAME example.pick_then_place_refuses${_name}
        COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:pick_then_place> "-DARGS=${_parts}"
                "-DEXPECT=${_expect}; run with --help" -P ${CMAKE_CURRENT_SOURCE_DIR}/check_refused.cmake)
    endforeach()
    set_tests_properties(example.pick_then_place PROPERTIES LABELS closed_loop TIMEOUT 300
      ENVIRONMENT "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/test/sim/lsan.supp")
  endif()
  if(TARGET servo_on_visp_robot)
    add_test(NAME example.servo_on_visp_robot COMMAND servo_on_visp_robot)
    set_tests_properties(example.servo_on_visp_robot PROPERTIES LABELS closed_loop)
  endif()
endif()
