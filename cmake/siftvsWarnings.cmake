# siftvs_set_warnings(<target>): the project's own code is warning-clean under these flags.
function(siftvs_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
    -Wno-sign-conversion)
  if(SIFTVS_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
option(SIFTVS_WARNINGS_AS_ERRORS "Treat warnings in siftvs' own code as errors" OFF)
