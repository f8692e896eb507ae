gazelight_add_test(engine_test SOURCES scene_graph_test.cpp frame_loop_test.cpp lamp_flare_test.cpp
                   video_texture_test.cpp tile_binning_test.cpp effective_lights_test.cpp lod_selection_test.cpp
                   foveated_eye_test.cpp display_in_display_eye_test.cpp
                   LIBS gazelight::engine LABELS engine)
gazelight_add_test(eye_workers_test SOURCES eye_workers_test.cpp LIBS gazelight::engine LABELS engine)
if(NOT GAZELIGHT_SANITIZE)
  gazelight_add_test(engine_allocation_test SOURCES frame_allocation_test.cpp video_texture_allocation_test.cpp
                     tile_binning_allocation_test.cpp
                     LIBS gazelight::engine gazelight_allocation_counter LABELS engine alloc)
  gazelight_add_test(eye_workers_allocation_test SOURCES eye_workers_allocation_test.cpp
                     LIBS gazelight::engine gazelight_allocation_counter LABELS engine alloc)
endif()
# `gazelight render` against the frame loop: the command as a user runs it, so the CLI is built first.
gazelight_add_test(render_paths_agree_test SOURCES render_paths_agree_test.cpp
                   LIBS gazelight::engine gazelight_test_cli LABELS engine cli)
if(DEFINED GAZELIGHT_CLI_FOR_TESTS)
  target_compile_definitions(render_paths_agree_test PRIVATE GAZELIGHT_EXECUTABLE="${GAZELIGHT_CLI_FOR_TESTS}")
else()
  target_compile_definitions(render_paths_agree_test PRIVATE GAZELIGHT_EXECUTABLE="$<TARGET_FILE:gazelight>")
endif()
add_dependencies(render_paths_agree_test gazelight)
