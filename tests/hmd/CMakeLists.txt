# HMD tests: profiles, the stereo rig, sync codes and presenters; head tracking in tracking/.
gazelight_add_test(hmd_tests
  SOURCES profile_test.cpp stereo_rig_test.cpp sync_code_test.cpp presenter_test.cpp
  LIBS gazelight::hmd gazelight::platform
  LABELS hmd)

add_subdirectory(tracking)
