# Tests of siftvs::control: one executable per source file of src/control (controllers share one).
siftvs_add_gtest(test_controllers SOURCES test_controllers.cpp LIBS siftvs::control siftvs::synthetic)
siftvs_add_gtest(test_controller_factory SOURCES test_controller_factory.cpp LIBS siftvs_control_internal)
siftvs_add_gtest(test_servo_loop SOURCES test_servo_loop.cpp LIBS siftvs::control)
siftvs_add_gtest(test_run_score SOURCES test_run_score.cpp LIBS siftvs::control)
siftvs_add_gtest(test_simulator_camera_robot SOURCES test_simulator_camera_robot.cpp LIBS siftvs::control)
siftvs_add_gtest(test_view_graph SOURCES test_view_graph.cpp LIBS siftvs::control)
siftvs_add_gtest(test_route_follower SOURCES test_route_follower.cpp LIBS siftvs::control)
siftvs_add_gtest(test_plane_homography_controller SOURCES test_plane_homography_controller.cpp LIBS siftvs::control)
