gazelight_add_test(gles1_test SOURCES egl_test.cpp gles1_state_test.cpp gles1_draw_test.cpp
                   LIBS gazelight::egl gazelight::gles1 LABELS gles1)
