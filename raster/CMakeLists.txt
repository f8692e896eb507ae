gazelight_add_module(raster
  SOURCES src/pixel_format.cpp src/render_target.cpp src/texture.cpp src/clipper.cpp
          src/triangle_setup.cpp src/fragment.cpp src/fill_scalar.cpp src/fill_blocks.cpp
          src/fill_blocks_textured.cpp src/vertex_stage.cpp src/rasterizer.cpp
          src/tile_renderer.cpp src/tile_worker_pool.cpp  # tile binning + worker pool (issue 5)
  PUBLIC_DEPS glm::glm gazelight::core Threads::Threads)
