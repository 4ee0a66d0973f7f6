cmake_minimum_required(VERSION 3.25)
project(siftvs
  VERSION 0.1.0
  DESCRIPTION "Decoupled visual servoing with weighted moments of SIFT features, for ViSP"
  LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SIFTVS_BUILD_SIM        "Build the MuJoCo/OSMesa simulator (siftvs::sim)"       ON)
option(SIFTVS_BUILD_PERCEPTION "Build the SIFT perception library (siftvs::perception)" ON)
option(SIFTVS_BUILD_APPS       "Build the headless command-line programs"               ON)
option(SIFTVS_BUILD_TESTS      "Build the GoogleTest suite (ctest)"                     ON)
option(SIFTVS_BUILD_BENCHMARKS "Build the Google Benchmark programs"                    ON)
option(SIFTVS_BUILD_EXAMPLES   "Build the examples in-tree"                             ON)
option(SIFTVS_BUILD_FUZZERS    "Build the libFuzzer targets (clang; the fuzz preset)"    OFF)
option(SIFTVS_BUILD_PYTHON     "Build the Python module (pybind11; needs the apps and the simulator)" ON)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
include(siftvsWarnings)
include(siftvsLibrary)

# ViSP's config imports non-namespaced targets; the Debian multiarch include directory is only
# reachable through VISP_INCLUDE_DIRS (see docs), so both are used.
find_package(VISP 3.5 REQUIRED COMPONENTS visp_core visp_visual_features visp_vs visp_robot visp_vision)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

# src/common: the small internal helpers (Numeric.h) every library and program shares; build tree only
add_library(siftvs_common_internal INTERFACE)
target_include_directories(siftvs_common_internal INTERFACE ${PROJECT_SOURCE_DIR}/src/common)

add_subdirectory(src/features)
add_subdirectory(src/control)
add_subdirectory(src/synthetic)
if(SIFTVS_BUILD_SIM)
  add_subdirectory(src/sim)
endif()
if(SIFTVS_BUILD_PERCEPTION)
  add_subdirectory(src/perception)
endif()
if(SIFTVS_BUILD_SIM AND SIFTVS_BUILD_PERCEPTION)
  add_subdirectory(src/experiments)
endif()
if(SIFTVS_BUILD_APPS)
  add_subdirectory(apps)
endif()
if(SIFTVS_BUILD_PYTHON AND SIFTVS_BUILD_APPS AND SIFTVS_BUILD_SIM AND SIFTVS_BUILD_PERCEPTION)
  add_subdirectory(python) # before the tests: they find Python 3 after the module has chosen Debian's
endif()
if(SIFTVS_BUILD_TESTS)
  enable_testing() # before the examples, whose runs are tests too
endif()
if(SIFTVS_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(SIFTVS_BUILD_TESTS)
  add_subdirectory(test)
endif()

if(SIFTVS_BUILD_FUZZERS)
  enable_testing()
  add_subdirectory(test/fuzz)
endif()

include(siftvsPackaging)
include(siftvsDocs)
