# siftvs_render: headless CLI writing the camera image (and optionally depth) of a scene.
add_executable(siftvs_render main.cpp DepthFile.cpp)
target_link_libraries(siftvs_render PRIVATE siftvs_app_usage siftvs::sim CLI11::CLI11 opencv_imgcodecs opencv_core)
siftvs_set_warnings(siftvs_render)
install(TARGETS siftvs_render RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
