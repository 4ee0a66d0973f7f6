# The siftvs Python module (pybind11, Debian's pybind11-dev): built beside the C++ libraries into
# build/<preset>/python (PYTHONPATH=build/<preset>/python imports it from the build tree) and installed
# into <prefix>/lib/python3/dist-packages. It needs Debian's own python3 (python3-dev, python3-numpy):
# another interpreter first on PATH (pyenv, a venv) would give another ABI, so /usr/bin/python3 is taken
# unless Python_EXECUTABLE is set.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "the interpreter the Python module is built for")
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.10 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(WARNING "siftvs: pybind11 not found (apt install pybind11-dev python3-dev): no Python module")
  return()
endif()

# the programs' static libraries it links (the samplers, the option names) are made position-independent,
# as the siftvs libraries are; NO_EXTRAS: no link-time optimization (a minute of serial LTO) and no stripping
set_target_properties(siftvs_app_usage siftvs_app_perception siftvs_app_common siftvs_benchmark_core
  PROPERTIES POSITION_INDEPENDENT_CODE ON)
pybind11_add_module(siftvs_python MODULE NO_EXTRAS
  Module.cpp
  Errors.cpp
  Arrays.cpp
  BindPerception.cpp
  BindControl.cpp
  BindSim.cpp
)
set_target_properties(siftvs_python PROPERTIES
  OUTPUT_NAME siftvs
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_compile_definitions(siftvs_python PRIVATE SIFTVS_VERSION="${PROJECT_VERSION}")
target_link_libraries(siftvs_python PRIVATE siftvs::experiments siftvs::perception siftvs::control siftvs::features
  siftvs_benchmark_core)
siftvs_set_warnings(siftvs_python)
install(TARGETS siftvs_python LIBRARY DESTINATION lib/python3/dist-packages COMPONENT python)
