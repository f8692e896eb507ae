gazelight_add_module(raster
  SOURCES src/pixel_format.cpp src/render_target.cpp src/texture.cpp src/clipper.cpp
          src/triangle_setup.cpp src/fragment.cpp src/fill_scalar.cpp src/fill_blocks.cpp
          src/fill_blocks_textured.cpp src/vertex_stage.cpp src/rasterizer.cpp
          src/tile_renderer.cpp src/tile_worker_pool.cpp  # tile binning + worker pool
  PUBLIC_DEPS glm::glm gazelight::core Threads::Threads)
# Its TileRendererImpl (declared in the public header) holds types of the file's anonymous namespace;
# inside a unity batch (GAZELIGHT_UNITY_LIBRARIES) GCC's -Wsubobject-linkage would flag every one.
set_source_files_properties(src/tile_renderer.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
# ARMv7 NEON flushes denormals to zero, so GCC keeps float vectors on scalar VFP unless unsafe maths
# is allowed; -funsafe-math-optimizations lets it use NEON for the block fill's float lanes, and the
# flags after it turn each of its value-changing parts back off (no reassociation, no reciprocals,
# signed zeros, trapping maths). Denormals are flushed on every CPU (src/flush_denormals.hpp), so the
# NEON lanes compute the scalar reference's bits (tests/raster/fill_path_equivalence_test.cpp, and
# the x86 images under qemu).
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^armv7")
  set_source_files_properties(src/fill_blocks.cpp src/fill_blocks_textured.cpp PROPERTIES COMPILE_OPTIONS
    "-funsafe-math-optimizations;-fno-associative-math;-fno-reciprocal-math;-fsigned-zeros;-ftrapping-math")
endif()
