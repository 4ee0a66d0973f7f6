# Runs siftvs_render with bad ARGS and checks it fails cleanly: exit code 1 (runtime error) or 2
# (usage error; then one line naming the problem and pointing to --help, no help dump), never 0 and never a crash.
# Usage: cmake -DRENDER=... "-DARGS=a;b" [-DEXPECT_USAGE=ON] -P check_render_cli_rejects.cmake
execute_process(COMMAND "${RENDER}" ${ARGS} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT (rc STREQUAL "1" OR rc STREQUAL "2"))
  message(FATAL_ERROR "expected exit code 1 or 2, got '${rc}':\n${out}\n${err}")
endif()
if(err STREQUAL "")
  message(FATAL_ERROR "no error message on stderr")
endif()
string(REGEX MATCHALL "\n" newlines "${err}")
list(LENGTH newlines lines)
if(EXPECT_USAGE AND NOT (rc STREQUAL "2" AND lines EQUAL 1 AND err MATCHES "run siftvs_render --help" AND out STREQUAL ""))
  message(FATAL_ERROR "expected exit code 2 and one line pointing to --help, got ${rc}:\n${out}\n${err}")
endif()
