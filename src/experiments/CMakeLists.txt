# siftvs::experiments: what the headless programs are made of: the rendered observer (MuJoCo image
# -> SIFT matches), a simulated servo set up once for many runs, log.csv, summary.json and video.
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc videoio)
siftvs_add_library(experiments SOURCES
  CsvLog.cpp
  IdealObserver.cpp
  KeyViews.cpp
  Perturbations.cpp
  TexturePerturbation.cpp
  RenderedObserver.cpp
  RunSummary.cpp
  SimulatedServo.cpp
  VideoRecorder.cpp
)
target_link_libraries(siftvs_experiments PUBLIC siftvs::control siftvs::perception siftvs::sim siftvs::synthetic
  nlohmann_json::nlohmann_json opencv_core opencv_videoio PRIVATE opencv_imgproc)
