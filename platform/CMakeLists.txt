pkg_check_modules(DRM REQUIRED IMPORTED_TARGET libdrm)
gazelight_add_module(platform
  SOURCES src/image_io.cpp src/file_input.cpp src/file_output.cpp src/json_text.cpp src/serial_port.cpp
          src/companion_file.cpp src/display_backend.cpp src/display_convert.cpp src/display_pacer.cpp src/display_restore.cpp
          src/display_console.cpp src/display_fbdev.cpp src/display_kms.cpp src/display_kms_pair.cpp src/display_png.cpp
          src/v4l2_frame_convert.cpp src/v4l2_frame_exchange.cpp src/jpeg_structure.cpp src/v4l2_mjpeg.cpp src/v4l2_probe.cpp
          src/v4l2_stream.cpp src/v4l2_capture.cpp src/v4l2_output.cpp
  PUBLIC_DEPS gazelight::core gazelight::raster nlohmann_json::nlohmann_json
  PRIVATE_DEPS ${GAZELIGHT_STB} Threads::Threads PkgConfig::DRM)

# The desktop preview window (display_sdl.hpp): a module loaded at run time, gazelight-display-sdl.so,
# the only gazelight binary that links SDL2, so neither the installed platform library nor the CLI
# does. The CLI links gazelight_display_window, which loads it on `--display window`; without sdl2
# its open says the build has no window.
pkg_check_modules(SDL2 IMPORTED_TARGET sdl2)
add_library(gazelight_display_window STATIC src/display_sdl_common.cpp src/display_window_loader.cpp)
target_link_libraries(gazelight_display_window PUBLIC gazelight::platform PRIVATE ${CMAKE_DL_LIBS})
gazelight_configure_target(gazelight_display_window)
if(SDL2_FOUND)
  add_library(gazelight_display_sdl MODULE src/display_sdl.cpp)
  set_target_properties(gazelight_display_sdl PROPERTIES PREFIX "" OUTPUT_NAME gazelight-display-sdl
                                                         CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  # Its own copy of the little platform and raster code it uses (the refresh pacer, the frame
  # buffer), kept private: only its entry point is exported, and only libraries it calls are needed.
  target_link_libraries(gazelight_display_sdl PRIVATE gazelight::platform PkgConfig::SDL2)
  target_link_options(gazelight_display_sdl PRIVATE LINKER:--exclude-libs,ALL LINKER:--as-needed)
  gazelight_configure_target(gazelight_display_sdl)
  install(TARGETS gazelight_display_sdl LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/gazelight COMPONENT window)
  # Where the installed CLI finds it: <prefix>/lib/gazelight relative to <prefix>/bin.
  file(RELATIVE_PATH installed_window_module_from_bindir ${CMAKE_INSTALL_FULL_BINDIR}
       ${CMAKE_INSTALL_FULL_LIBDIR}/gazelight)
  target_compile_definitions(gazelight_display_window PRIVATE GAZELIGHT_HAS_WINDOW_MODULE=1
      GAZELIGHT_INSTALLED_WINDOW_MODULE_FROM_BINDIR="${installed_window_module_from_bindir}")
else()
  message(STATUS "gazelight: sdl2 not found, building without the preview window (--display window)")
  target_compile_definitions(gazelight_display_window PRIVATE GAZELIGHT_HAS_WINDOW_MODULE=0)
endif()
