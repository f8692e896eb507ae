pkg_check_modules(DRM REQUIRED IMPORTED_TARGET libdrm)
gazelight_add_module(platform
  SOURCES src/image_io.cpp src/file_input.cpp src/file_output.cpp src/json_text.cpp src/serial_port.cpp
          src/display_backend.cpp src/display_convert.cpp src/display_pacer.cpp src/display_restore.cpp
          src/display_console.cpp src/display_fbdev.cpp src/display_kms.cpp src/display_kms_pair.cpp src/display_png.cpp
          src/v4l2_frame_convert.cpp src/v4l2_frame_exchange.cpp src/jpeg_structure.cpp src/v4l2_mjpeg.cpp src/v4l2_probe.cpp
          src/v4l2_stream.cpp src/v4l2_capture.cpp src/v4l2_output.cpp
  PUBLIC_DEPS gazelight::core gazelight::raster nlohmann_json::nlohmann_json
  PRIVATE_DEPS ${GAZELIGHT_STB} Threads::Threads PkgConfig::DRM)

# The desktop preview window (display_sdl.hpp), optional: a library of its own that only the CLI
# links, so the installed platform module does not depend on SDL2. Without sdl2 a stub says so.
pkg_check_modules(SDL2 IMPORTED_TARGET sdl2)
if(SDL2_FOUND)
  add_library(gazelight_display_window STATIC src/display_sdl_common.cpp src/display_sdl.cpp)
  target_link_libraries(gazelight_display_window PUBLIC gazelight::platform PRIVATE PkgConfig::SDL2)
else()
  message(STATUS "gazelight: sdl2 not found, building without the preview window (--display window)")
  add_library(gazelight_display_window STATIC src/display_sdl_common.cpp src/display_sdl_unavailable.cpp)
  target_link_libraries(gazelight_display_window PUBLIC gazelight::platform)
endif()
gazelight_configure_target(gazelight_display_window)
