# Tests of the Python figure and report scripts (plot_run.py, paper_figures.py, robustness_table.py,
# lookat_table.py, photometric_table.py).
# They need Debian's /usr/bin/python3 with python3-matplotlib and python3-numpy; a `python3` earlier
# on PATH (e.g. pyenv's) usually lacks matplotlib, so only /usr/bin is searched.
find_program(SIFTVS_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)

set(_siftvs_plotting_ok FALSE)
if(SIFTVS_PYTHON3)
  execute_process(
    COMMAND ${SIFTVS_PYTHON3} -c "import numpy, matplotlib"
    RESULT_VARIABLE _siftvs_mpl_result
    OUTPUT_QUIET ERROR_QUIET)
  if(_siftvs_mpl_result EQUAL 0)
    set(_siftvs_plotting_ok TRUE)
  endif()
endif()

if(_siftvs_plotting_ok)
  add_test(NAME scripts.plotting
    COMMAND ${SIFTVS_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_plotting.py)
  set_tests_properties(scripts.plotting PROPERTIES
    ENVIRONMENT "SIFTVS_SCRIPTS_DIR=${PROJECT_SOURCE_DIR}/scripts;MPLBACKEND=Agg"
    LABELS scripts
    TIMEOUT 120)
  add_test(NAME scripts.route_figure
    COMMAND ${SIFTVS_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_route_figure.py)
  set_tests_properties(scripts.route_figure PROPERTIES
    ENVIRONMENT "SIFTVS_SCRIPTS_DIR=${PROJECT_SOURCE_DIR}/scripts;MPLBACKEND=Agg" LABELS scripts TIMEOUT 120)
else()
  message(WARNING "scripts.plotting test skipped: /usr/bin/python3 with numpy and matplotlib "
                  "not found (apt-get install python3-matplotlib python3-numpy)")
endif()

# the report scripts that need only the standard library, one test each
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  foreach(script robustness_table lookat_table handover_table photometric_table)
    add_test(NAME scripts.${script} COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_${script}.py)
    set_tests_properties(scripts.${script} PROPERTIES
      ENVIRONMENT "SIFTVS_SCRIPTS_DIR=${PROJECT_SOURCE_DIR}/scripts" LABELS scripts TIMEOUT 60)
  endforeach()
endif()

# scripts/test.sh refuses an argument it does not know before installing or building anything
find_program(SIFTVS_BASH NAMES bash)
if(SIFTVS_BASH)
  add_test(NAME scripts.test_sh_unknown_argument COMMAND ${SIFTVS_BASH} ${PROJECT_SOURCE_DIR}/scripts/test.sh --bogus)
  set_tests_properties(scripts.test_sh_unknown_argument PROPERTIES
    PASS_REGULAR_EXPRESSION "usage: scripts/test.sh \\[--all\\]" LABELS scripts TIMEOUT 30)
endif()
