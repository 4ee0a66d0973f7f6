# What the command-line programs share: option groups (scene, controller, perception, loop) and
# the plot-script call. A static library, so the CLI tests can link it too.
# Usage: how every program refuses a command line (one line, readable ranges); CLI11 alone.
add_library(siftvs_app_usage STATIC Usage.cpp)
target_include_directories(siftvs_app_usage PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(siftvs_app_usage PUBLIC CLI11::CLI11)
siftvs_set_warnings(siftvs_app_usage)

# PerceptionOptions: the perception flags of siftvs_servo, siftvs_benchmark and siftvs_live.
add_library(siftvs_app_perception STATIC PerceptionOptions.cpp)
target_link_libraries(siftvs_app_perception PUBLIC siftvs_app_usage siftvs::perception)
siftvs_set_warnings(siftvs_app_perception)

add_library(siftvs_app_common STATIC CommandLine.cpp PlotScript.cpp)
target_include_directories(siftvs_app_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(siftvs_app_common PUBLIC siftvs::experiments siftvs_app_perception CLI11::CLI11 PRIVATE siftvs_common_internal)
target_compile_definitions(siftvs_app_common PRIVATE SIFTVS_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/scripts/plot_run.py")
siftvs_set_warnings(siftvs_app_common)
