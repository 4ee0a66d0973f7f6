# A ViSP application servoing across large views through a visual memory: ViSP's image simulator and
# simulated camera, siftvs' perception (memory, matching) and control (route, loop).
# Standalone: cmake -S . -B build -DCMAKE_PREFIX_PATH=<prefix>
cmake_minimum_required(VERSION 3.25)
project(siftvs_example_servo_across_views LANGUAGES CXX)

if(NOT TARGET siftvs::perception)
  find_package(siftvs 0.1 REQUIRED)
endif()
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)

add_executable(servo_across_views main.cpp)
target_compile_features(servo_across_views PRIVATE cxx_std_17)
target_link_libraries(servo_across_views PRIVATE siftvs::perception siftvs::control opencv_core opencv_imgproc
  opencv_imgcodecs)
