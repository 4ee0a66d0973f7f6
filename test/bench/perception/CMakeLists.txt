# bench_perception: the naive OpenCV pipeline against siftvs' default SiftMatcher on rendered frames, at three
# resolutions, and the pipeline's levers one at a time (Google Benchmark; not a ctest test).
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc features2d calib3d)

add_library(siftvs_bench_sequence STATIC RenderedSequence.cpp)
target_link_libraries(siftvs_bench_sequence PUBLIC siftvs::sim opencv_core opencv_imgproc)
siftvs_set_warnings(siftvs_bench_sequence)

add_executable(bench_perception bench_perception.cpp)
target_link_libraries(bench_perception PRIVATE siftvs_bench_sequence siftvs_perception_internal opencv_features2d
  opencv_calib3d benchmark::benchmark)
siftvs_set_warnings(bench_perception)
