# A ViSP application that adds siftvs features to its own vpServo task.
# Standalone: cmake -S . -B build -DCMAKE_PREFIX_PATH=<siftvs install prefix>
cmake_minimum_required(VERSION 3.25)
project(siftvs_example_servo_with_vpservo LANGUAGES CXX)

if(NOT TARGET siftvs::features)
  find_package(siftvs 0.1 REQUIRED)
endif()

add_executable(servo_with_vpservo main.cpp)
target_compile_features(servo_with_vpservo PRIVATE cxx_std_17)
target_link_libraries(servo_with_vpservo PRIVATE siftvs::features siftvs::synthetic)
