# A ViSP application servoing with a ViSP robot and a ViSP frame grabber: VispRobot on vpSimulatorViper850,
# GrabberObserver on ViSP's image simulator (PlaneImageGrabber), siftvs' perception and control.
# Standalone: cmake -S . -B build -DCMAKE_PREFIX_PATH=<prefix>
cmake_minimum_required(VERSION 3.25)
project(siftvs_example_servo_on_visp_robot LANGUAGES CXX)

if(NOT TARGET siftvs::perception)
  find_package(siftvs 0.1 REQUIRED)
endif()
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc)

add_executable(servo_on_visp_robot main.cpp)
target_compile_features(servo_on_visp_robot PRIVATE cxx_std_17)
target_link_libraries(servo_on_visp_robot PRIVATE siftvs::perception siftvs::control opencv_core opencv_imgproc)
