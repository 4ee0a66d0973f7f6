# Only in sanitizer builds (the `debug` preset): a sanitizer report must fail its test.
add_executable(sanitizer_probe sanitizer_probe.cpp)
foreach(kind_expect "ubsan;runtime error: signed integer overflow" "asan;heap-buffer-overflow")
  list(GET kind_expect 0 kind)
  list(GET kind_expect 1 expect)
  add_test(NAME sanitizer.${kind}_report_fails_the_test
    COMMAND ${CMAKE_COMMAND} -DPROBE=$<TARGET_FILE:sanitizer_probe> -DKIND=${kind} "-DEXPECT=${expect}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_probe.cmake)
  set_tests_properties(sanitizer.${kind}_report_fails_the_test PROPERTIES LABELS sanitizer TIMEOUT 60)
endforeach()
