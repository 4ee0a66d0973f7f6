# siftvs_live: the servo on a ViSP camera or video and a ViSP robot (real or simulated), with a window.
# ViSP and OpenCV only: no MuJoCo, no OSMesa.
find_package(VISP 3.5 REQUIRED COMPONENTS visp_core visp_io visp_gui visp_sensor visp_robot)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgcodecs videoio)
find_package(X11 REQUIRED)

add_executable(siftvs_live main.cpp ExitStatus.cpp LiveOptions.cpp LiveRig.cpp DryRunRobot.cpp AnnotatedView.cpp LiveView.cpp
  LiveLog.cpp FrameRate.cpp WindowLoss.cpp)
target_link_libraries(siftvs_live PRIVATE siftvs_app_perception siftvs::perception siftvs::control CLI11::CLI11 visp_io visp_gui
  visp_sensor visp_robot opencv_core opencv_imgcodecs opencv_videoio X11::X11)
siftvs_set_warnings(siftvs_live)
install(TARGETS siftvs_live RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
