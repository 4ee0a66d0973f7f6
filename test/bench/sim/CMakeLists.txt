# bench_sim: render and physics timings of siftvs::sim (Google Benchmark; not a ctest test).
add_executable(bench_sim bench_sim.cpp)
target_link_libraries(bench_sim PRIVATE siftvs::sim benchmark::benchmark)
siftvs_set_warnings(bench_sim)
