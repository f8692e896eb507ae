add_executable(gazelight main.cpp text_input.cpp cmd_vdl_eval.cpp cmd_render.cpp cmd_light_eval.cpp cmd_track.cpp cmd_hmd.cpp cmd_run.cpp cmd_figure.cpp)
target_link_libraries(gazelight PRIVATE gazelight::engine gazelight::scene gazelight::lighting gazelight::raster
                                        gazelight::platform gazelight::hmd CLI11::CLI11
                                        nlohmann_json::nlohmann_json)
gazelight_configure_target(gazelight)
install(TARGETS gazelight RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
