# Renders the same view with llvmpipe's default rasteriser threads and with LP_NUM_THREADS 0, 1 and 2, and fails
# unless every image is identical to the byte: the thread count changes the time, never what SIFT sees.
# Usage: cmake -DRENDER=... -DOUT=DIR -DARGS=a;b;c -P check_render_threads.cmake
file(MAKE_DIRECTORY "${OUT}")
set(reference "${OUT}/threads_default.png")
file(REMOVE "${reference}")
execute_process(COMMAND "${CMAKE_COMMAND}" -E env --unset=LP_NUM_THREADS "${RENDER}" ${ARGS} --out "${reference}"
  RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "siftvs_render failed (${rc}): ${err}")
endif()
foreach(threads IN ITEMS 0 1 2)
  set(image "${OUT}/threads_${threads}.png")
  file(REMOVE "${image}")
  execute_process(COMMAND "${CMAKE_COMMAND}" -E env LP_NUM_THREADS=${threads} "${RENDER}" ${ARGS} --out "${image}"
    RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "siftvs_render with LP_NUM_THREADS=${threads} failed (${rc}): ${err}")
  endif()
  execute_process(COMMAND "${CMAKE_COMMAND}" -E compare_files "${reference}" "${image}" RESULT_VARIABLE differs)
  if(NOT differs EQUAL 0)
    message(FATAL_ERROR "LP_NUM_THREADS=${threads} renders another image than the default")
  endif()
endforeach()
