# Two goals in one visual memory, servoed to one after the other (a pick then a place), on siftvs' MuJoCo
# tabletop: the simulated servo and the teach (siftvs::experiments), the memory and the routes.
# Standalone: cmake -S . -B build -DCMAKE_PREFIX_PATH=<prefix>
cmake_minimum_required(VERSION 3.25)
project(siftvs_example_pick_then_place LANGUAGES CXX)

if(NOT TARGET siftvs::experiments)
  find_package(siftvs 0.1 REQUIRED)
endif()

add_executable(pick_then_place main.cpp)
target_compile_features(pick_then_place PRIVATE cxx_std_17)
target_link_libraries(pick_then_place PRIVATE siftvs::experiments)
