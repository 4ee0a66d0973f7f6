add_executable(bench_features bench_features.cpp)
target_link_libraries(bench_features PRIVATE siftvs::features siftvs::synthetic benchmark::benchmark)
siftvs_set_warnings(bench_features)
