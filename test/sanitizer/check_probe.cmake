# Runs sanitizer_probe KIND and passes only when it exits non-zero with the sanitizer's report
# (EXPECT) in its output: a report must fail the test that triggers it.
execute_process(COMMAND ${PROBE} ${KIND} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(code EQUAL 0)
  message(FATAL_ERROR "sanitizer_probe ${KIND} exited 0: the sanitizer report did not fail it\n${err}")
endif()
if(NOT "${out}${err}" MATCHES "${EXPECT}")
  message(FATAL_ERROR "sanitizer_probe ${KIND} failed (${code}) without the expected report '${EXPECT}'\n${err}")
endif()
