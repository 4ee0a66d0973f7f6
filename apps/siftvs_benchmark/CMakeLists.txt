# siftvs_benchmark: every method on the same starts, in-process on the library loop. Its parts are
# a static library so the tests can link them.
add_library(siftvs_benchmark_core STATIC
  Aggregate.cpp
  Benchmark.cpp
  BenchmarkConfig.cpp
  Outputs.cpp
  Progress.cpp
  RunRow.cpp
  StartGenerator.cpp
  Statistics.cpp
  Worker.cpp
)
target_include_directories(siftvs_benchmark_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(siftvs_benchmark_core PUBLIC siftvs_app_common siftvs::experiments siftvs::synthetic
  PRIVATE siftvs_common_internal)
siftvs_set_warnings(siftvs_benchmark_core)
find_package(Threads REQUIRED)
target_link_libraries(siftvs_benchmark_core PUBLIC Threads::Threads)

add_executable(siftvs_benchmark main.cpp)
target_link_libraries(siftvs_benchmark PRIVATE siftvs_benchmark_core CLI11::CLI11)
siftvs_set_warnings(siftvs_benchmark)
install(TARGETS siftvs_benchmark RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${PROJECT_SOURCE_DIR}/scripts/benchmark_figures.py DESTINATION ${CMAKE_INSTALL_DATADIR}/siftvs/scripts)
