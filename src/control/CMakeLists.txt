# siftvs::control: the controllers (the paper's schemes through MomentServo, ViSP's point IBVS,
# image moments and photometric servoing), the robot and observer interfaces, the one servo loop and its scoring. ViSP and
# Eigen only: no MuJoCo, no OpenCV (ViSP's vision module for the homography of a route's legs).
siftvs_add_library(control SOURCES
  ControllerFactory.cpp
  EssentialMatrixController.cpp
  ImageMomentsController.cpp
  LoopOutcome.cpp
  MomentController.cpp
  PhotometricController.cpp
  PlaneHomographyController.cpp
  PointIbvsController.cpp
  PointStageController.cpp
  PoseTwist.cpp
  Robot.cpp
  RouteFollower.cpp
  RunScore.cpp
  ServoLoop.cpp
  SimulatorCameraRobot.cpp
  ViewGraph.cpp
  VispRobot.cpp
  VispTaskController.cpp
)
target_link_libraries(siftvs_control PUBLIC siftvs::features visp_vs visp_robot visp_vision)
