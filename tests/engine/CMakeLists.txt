gazelight_add_test(engine_test SOURCES scene_graph_test.cpp frame_loop_test.cpp lamp_flare_test.cpp
                   video_texture_test.cpp tile_binning_test.cpp effective_lights_test.cpp
                   LIBS gazelight::engine LABELS engine)
gazelight_add_test(eye_workers_test SOURCES eye_workers_test.cpp LIBS gazelight::engine LABELS engine)
if(NOT GAZELIGHT_SANITIZE)
  gazelight_add_test(engine_allocation_test SOURCES frame_allocation_test.cpp video_texture_allocation_test.cpp
                     tile_binning_allocation_test.cpp
                     LIBS gazelight::engine gazelight_allocation_counter LABELS engine alloc)
  gazelight_add_test(eye_workers_allocation_test SOURCES eye_workers_allocation_test.cpp
                     LIBS gazelight::engine gazelight_allocation_counter LABELS engine alloc)
endif()
