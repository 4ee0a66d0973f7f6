# siftvs_servo: the closed-loop binary. Its parts are a static library so the tests can link them.
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio)
add_library(siftvs_servo_core STATIC
  RunLog.cpp
  ServoRun.cpp
  TwistControllers.cpp
)
target_include_directories(siftvs_servo_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(siftvs_servo_core PUBLIC siftvs::features siftvs::perception siftvs::sim
  nlohmann_json::nlohmann_json ${OpenCV_LIBS})
siftvs_set_warnings(siftvs_servo_core)

add_executable(siftvs_servo main.cpp)
target_link_libraries(siftvs_servo PRIVATE siftvs_servo_core CLI11::CLI11)
target_compile_definitions(siftvs_servo PRIVATE SIFTVS_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/scripts/plot_run.py")
siftvs_set_warnings(siftvs_servo)
install(TARGETS siftvs_servo RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${PROJECT_SOURCE_DIR}/scripts/plot_run.py ${PROJECT_SOURCE_DIR}/scripts/siftvs_plotting.py
              ${PROJECT_SOURCE_DIR}/scripts/paper_figures.py
        DESTINATION ${CMAKE_INSTALL_DATADIR}/siftvs/scripts)
