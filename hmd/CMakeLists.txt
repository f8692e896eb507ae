gazelight_add_module(hmd
  SOURCES src/camera.cpp
  PUBLIC_DEPS glm::glm gazelight::core)
