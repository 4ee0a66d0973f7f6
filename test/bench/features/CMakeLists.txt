add_executable(bench_features bench_features.cpp)
# siftvs_features_internal: it times LineDistortionPairSelection (src/features) on its own
target_link_libraries(bench_features PRIVATE siftvs_features_internal siftvs::synthetic benchmark::benchmark)
siftvs_set_warnings(bench_features)
