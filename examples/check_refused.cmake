# Runs PROGRAM with ARGS and checks that it refuses them as a usage error: exit status 2, nothing on stdout,
# exactly one line on stderr matching EXPECT (a regular expression), no help text.
# Usage: cmake -DPROGRAM=... "-DARGS=a;b" "-DEXPECT=regex" -P check_refused.cmake
execute_process(COMMAND "${PROGRAM}" ${ARGS} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc STREQUAL "2")
  message(FATAL_ERROR "expected exit status 2, got '${rc}':\n${out}\n${err}")
endif()
if(NOT out STREQUAL "")
  message(FATAL_ERROR "expected nothing on stdout (no motion, no help), got:\n${out}")
endif()
string(REGEX MATCHALL "\n" newlines "${err}")
list(LENGTH newlines lines)
if(NOT lines EQUAL 1 OR NOT err MATCHES "${EXPECT}")
  message(FATAL_ERROR "expected one line matching '${EXPECT}' on stderr, got ${lines}:\n${err}")
endif()
