# The engine: the scene graph (node transforms, animation, attachments) and the per-frame loop that
# runs the view-dependent light controllers per eye, lights and rasterizes a scene.
gazelight_add_module(engine
  SOURCES src/scene_graph.cpp src/frame_loop.cpp src/head_path.cpp src/frame_stats.cpp src/lamp_flare.cpp
          src/effective_lights.cpp  # the head lamp and scaled lights, shared with the Mesa bench
          src/eye_workers.cpp  # one persistent worker per eye (gazelight run and bench)
          src/video_texture.cpp  # live V4L2 frames into a scene texture
          src/lod_selection.cpp  # view-dependent level of detail per eye
          src/foveated_eye.cpp  # a full-resolution inset in a low-resolution periphery
          src/foveation_check.cpp  # a foveated eye against the full-resolution render
          src/display_in_display_eye.cpp  # a wide view and an inset view per eye (Wide5)
  PUBLIC_DEPS gazelight::scene gazelight::lighting gazelight::raster gazelight::hmd Threads::Threads)
