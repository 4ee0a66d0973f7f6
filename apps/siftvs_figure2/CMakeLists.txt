add_executable(siftvs_figure2 main.cpp)
target_link_libraries(siftvs_figure2 PRIVATE siftvs_app_usage siftvs::experiments CLI11::CLI11)
siftvs_set_warnings(siftvs_figure2)
install(TARGETS siftvs_figure2 RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
