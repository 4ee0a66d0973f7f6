# What the command-line programs share: option groups (scene, controller, perception, loop) and
# the plot-script call. A static library, so the CLI tests can link it too.
add_library(siftvs_app_common STATIC CommandLine.cpp PlotScript.cpp)
target_include_directories(siftvs_app_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(siftvs_app_common PUBLIC siftvs::experiments CLI11::CLI11 PRIVATE siftvs_common_internal)
target_compile_definitions(siftvs_app_common PRIVATE SIFTVS_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/scripts/plot_run.py")
siftvs_set_warnings(siftvs_app_common)
