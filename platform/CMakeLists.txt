gazelight_add_module(platform
  SOURCES src/image_io.cpp
  PUBLIC_DEPS gazelight::core
  PRIVATE_DEPS PkgConfig::STB)
