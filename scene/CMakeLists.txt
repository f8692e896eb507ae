# Scenes: the JSON scene format (docs/scene-format.md), OBJ meshes, built-in primitives, textures, and
# the renderer that draws a scene with the rasterizer.
gazelight_add_module(scene
  SOURCES src/json_reader.cpp src/mesh.cpp src/obj_loader.cpp src/primitives.cpp src/scene.cpp
          src/scene_loader.cpp src/scene_renderer.cpp src/draw_order.cpp src/object_draw.cpp src/scene_file.cpp src/mtl_library.cpp src/transform.cpp src/lighting_json.cpp
          src/json_cursor.cpp src/vdl_request_parser.cpp src/vdl_request_readers.cpp src/scene_graph_json.cpp
          src/mesh_levels.cpp src/authored_levels.cpp src/nearest_point.cpp
  PUBLIC_DEPS gazelight::raster gazelight::lighting gazelight::hmd gazelight::platform nlohmann_json::nlohmann_json
  PRIVATE_DEPS tinyobjloader::tinyobjloader meshoptimizer::meshoptimizer)
