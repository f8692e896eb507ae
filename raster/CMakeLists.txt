gazelight_add_module(raster
  SOURCES src/pixel_format.cpp src/render_target.cpp src/texture.cpp src/clipper.cpp
          src/triangle_setup.cpp src/fragment.cpp src/fill_scalar.cpp src/fill_blocks.cpp
          src/fill_blocks_textured.cpp src/vertex_stage.cpp src/rasterizer.cpp
          src/tile_renderer.cpp src/tile_worker_pool.cpp  # tile binning + worker pool (issue 5)
  PUBLIC_DEPS glm::glm gazelight::core Threads::Threads)
# Its TileRendererImpl (declared in the public header) holds types of the file's anonymous namespace;
# inside a unity batch (GAZELIGHT_UNITY_LIBRARIES) GCC's -Wsubobject-linkage would flag every one.
set_source_files_properties(src/tile_renderer.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
