add_executable(gazelight main.cpp cmd_render.cpp cmd_light_eval.cpp)
target_link_libraries(gazelight PRIVATE gazelight::scene gazelight::lighting gazelight::raster
                                        gazelight::platform gazelight::hmd CLI11::CLI11
                                        nlohmann_json::nlohmann_json)
gazelight_configure_target(gazelight)
install(TARGETS gazelight RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
