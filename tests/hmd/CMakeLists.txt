gazelight_add_test(hmd_tests
  SOURCES profile_test.cpp stereo_rig_test.cpp sync_code_test.cpp presenter_test.cpp
          display_convert_test.cpp display_png_test.cpp display_pacer_test.cpp modeline_test.cpp
  LIBS gazelight::hmd gazelight::platform gazelight_test_support
  LABELS hmd)
