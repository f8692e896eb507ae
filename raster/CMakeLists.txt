gazelight_add_module(raster
  SOURCES src/pixel_format.cpp src/render_target.cpp src/texture.cpp src/clipper.cpp
          src/triangle_setup.cpp src/fragment.cpp src/fill_scalar.cpp src/fill_vector.cpp
          src/fill_blocks.cpp src/vertex_stage.cpp src/rasterizer.cpp
  PUBLIC_DEPS glm::glm gazelight::core)
