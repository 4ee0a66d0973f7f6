# libFuzzer targets (the `fuzz` preset: clang-16 with AddressSanitizer and UBSan). Each is also a
# ctest test that replays the seeds and runs a few thousand fresh inputs; scripts/fuzz.sh SECONDS
# runs each for longer.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SIFTVS_BUILD_FUZZERS needs clang (libFuzzer); use the `fuzz` preset")
endif()

set(SIFTVS_FUZZ_SEEDS "${CMAKE_CURRENT_BINARY_DIR}/seeds")
find_package(Python3 REQUIRED COMPONENTS Interpreter)
execute_process(
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/make_seeds.py ${SIFTVS_FUZZ_SEEDS}
  COMMAND_ERROR_IS_FATAL ANY)

# siftvs_add_fuzzer(<name> LIBS ...): one libFuzzer executable and its ctest entry.
function(siftvs_add_fuzzer name)
  cmake_parse_arguments(ARG "" "MAX_LEN" "LIBS;SOURCES" ${ARGN})
  add_executable(${name} ${name}.cpp ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  siftvs_set_warnings(${name})
  file(MAKE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/corpus/${name}")
  add_test(NAME fuzz.${name}
    COMMAND ${name} -runs=20000 -max_len=${ARG_MAX_LEN} -timeout=10
            "${CMAKE_CURRENT_BINARY_DIR}/corpus/${name}" "${SIFTVS_FUZZ_SEEDS}/${name}")
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT 600)
endfunction()

siftvs_add_fuzzer(fuzz_moment_servo MAX_LEN 4096 LIBS siftvs::features)
siftvs_add_fuzzer(fuzz_features MAX_LEN 4096 LIBS siftvs::features)
if(TARGET siftvs_perception)
  find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
  siftvs_add_fuzzer(fuzz_memory_json MAX_LEN 4096 LIBS siftvs::perception opencv_core opencv_imgproc opencv_imgcodecs)
endif()
if(TARGET siftvs_sim)
  siftvs_add_fuzzer(fuzz_texture MAX_LEN 8192 LIBS siftvs_sim_internal)
endif()
if(TARGET siftvs_sim)
  # the parser alone, not the whole benchmark program (perception, experiments) it lives in
  set(starts_dir ${PROJECT_SOURCE_DIR}/apps/siftvs_benchmark)
  siftvs_add_fuzzer(fuzz_starts_file MAX_LEN 2048 SOURCES ${starts_dir}/StartGenerator.cpp LIBS siftvs::sim siftvs_common_internal)
  target_include_directories(fuzz_starts_file PRIVATE ${starts_dir})
endif()
