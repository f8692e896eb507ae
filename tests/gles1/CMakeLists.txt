gazelight_add_test(gles1_test SOURCES egl_test.cpp gles1_state_test.cpp gles1_draw_test.cpp
                   LIBS gazelight::egl gazelight::gles1 gazelight::platform gazelight_test_cli LABELS gles1)
gazelight_add_test(gles1_helpers_test SOURCES gles1_helpers_test.cpp
                   LIBS gazelight::gles1_stereo gazelight::hmd gazelight::lighting LABELS gles1)
# The demo program as a user runs it: PNG frames of both eyes, and its errors.
gazelight_runnable_path(GAZELIGHT_GEARS_FOR_TESTS gazelight-gears)
gazelight_add_test(gles1_gears_test SOURCES gears_cli_test.cpp LIBS gazelight::platform gazelight_test_cli
                   LABELS gles1 cli)
target_compile_definitions(gles1_gears_test PRIVATE GAZELIGHT_GEARS="${GAZELIGHT_GEARS_FOR_TESTS}")
add_dependencies(gles1_gears_test gazelight-gears)
