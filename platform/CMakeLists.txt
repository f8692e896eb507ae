pkg_check_modules(DRM REQUIRED IMPORTED_TARGET libdrm)
gazelight_add_module(platform
  SOURCES src/image_io.cpp src/serial_port.cpp
          src/display_backend.cpp src/display_convert.cpp src/display_pacer.cpp src/display_restore.cpp
          src/display_console.cpp src/display_fbdev.cpp src/display_kms.cpp src/display_png.cpp
  PUBLIC_DEPS gazelight::core gazelight::raster
  PRIVATE_DEPS PkgConfig::STB Threads::Threads PkgConfig::DRM)
