# Runs siftvs_render with ARGS, --out OUT and --depth DEPTH, then checks that both files exist and
# that the image is not blank (a blank PNG of this size compresses to far below the bound).
# Usage: cmake -DRENDER=... -DOUT=... -DDEPTH=... -DARGS=a;b;c -P check_render_cli.cmake
file(REMOVE "${OUT}" "${DEPTH}")
execute_process(COMMAND "${RENDER}" ${ARGS} --out "${OUT}" --depth "${DEPTH}"
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "siftvs_render failed (${rc}):\n${out}\n${err}")
endif()
foreach(f IN ITEMS "${OUT}" "${DEPTH}")
  if(NOT EXISTS "${f}")
    message(FATAL_ERROR "siftvs_render did not write ${f}")
  endif()
endforeach()
file(SIZE "${OUT}" size)
if(size LESS 4000)
  message(FATAL_ERROR "${OUT} is only ${size} bytes: blank image?")
endif()
