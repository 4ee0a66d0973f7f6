find_package(GTest 1.12 REQUIRED)
include(GoogleTest)

# One precompiled header for every test executable: GoogleTest, ViSP's core matrices, Eigen and the
# standard headers most tests include are parsed once instead of in each of the ~100 test files.
add_library(siftvs_test_pch OBJECT pch/test_pch.cpp)
target_link_libraries(siftvs_test_pch PRIVATE siftvs::features GTest::gtest GTest::gmock)
target_precompile_headers(siftvs_test_pch PRIVATE
  <cmath> <limits> <random> <string> <vector> <iostream>
  <gtest/gtest.h> <Eigen/Core>
  <visp3/core/vpColVector.h> <visp3/core/vpHomogeneousMatrix.h> <visp3/core/vpMatrix.h>
  <siftvs/Exception.h>)
siftvs_set_warnings(siftvs_test_pch)

# siftvs_add_gtest(<name> SOURCES ... LIBS ...): one test executable, its tests registered with ctest.
function(siftvs_add_gtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;PROPERTIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} siftvs::features GTest::gtest GTest::gmock GTest::gtest_main)
  target_precompile_headers(${name} REUSE_FROM siftvs_test_pch)
  siftvs_set_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ${ARG_PROPERTIES})
endfunction()

add_subdirectory(common)
add_subdirectory(features)
add_subdirectory(control)
if(SIFTVS_BUILD_SIM)
  add_subdirectory(sim)
endif()
if(SIFTVS_BUILD_PERCEPTION)
  add_subdirectory(perception)
endif()
if(TARGET siftvs_experiments)
  add_subdirectory(experiments)
endif()
if(TARGET siftvs_benchmark_core)
  add_subdirectory(benchmark)
endif()
if(TARGET siftvs_servo_core)
  add_subdirectory(servo)
endif()
if(TARGET siftvs_app_common)
  add_subdirectory(apps)
endif()
if(TARGET siftvs_live)
  add_subdirectory(live)
endif()
if(TARGET siftvs_python)
  add_subdirectory(python)
endif()
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/scripts/CMakeLists.txt")
  add_subdirectory(scripts)
endif()
if(SIFTVS_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=[a-z,]*(address|undefined)")
  add_subdirectory(sanitizer)
endif()

# The house style (.clang-format, braces always) needs clang-format 16 for InsertBraces.
find_program(SIFTVS_CLANG_FORMAT NAMES clang-format-16)
if(SIFTVS_CLANG_FORMAT)
  add_test(NAME style.clang_format
    COMMAND ${CMAKE_COMMAND} -DCLANG_FORMAT=${SIFTVS_CLANG_FORMAT} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/style/check_format.cmake)
  set_tests_properties(style.clang_format PROPERTIES LABELS style TIMEOUT 120)
else()
  message(STATUS "siftvs: clang-format-16 not found; style.clang_format not added")
endif()

# Every relative link in README.md and docs/ names a file of the repository.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME doc.links COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/style/check_links.py
                                  ${PROJECT_SOURCE_DIR})
  set_tests_properties(doc.links PROPERTIES LABELS style TIMEOUT 60)
endif()
