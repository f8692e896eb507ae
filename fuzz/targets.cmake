# The fuzz targets of fuzz/: their sources and the libraries they call, for fuzz/CMakeLists.txt (the
# libFuzzer binaries) and tests/fuzz/CMakeLists.txt (the regression replay of every build).
set(GAZELIGHT_FUZZ_TARGETS
    scene_json obj_mtl image_decode hmd_profile trace bird_records usb_gazelight_report usb_wrap920_report
    video_yuyv video_mjpeg light_eval vdl_eval display_spec tracker_spec)
set(fuzz_dir ${CMAKE_CURRENT_LIST_DIR})
foreach(name IN LISTS GAZELIGHT_FUZZ_TARGETS)
  set(GAZELIGHT_FUZZ_${name}_SOURCES ${fuzz_dir}/${name}_fuzz.cpp)
endforeach()
set(GAZELIGHT_FUZZ_scene_json_LIBS gazelight::scene)
set(GAZELIGHT_FUZZ_obj_mtl_LIBS gazelight::scene)
set(GAZELIGHT_FUZZ_image_decode_LIBS gazelight::platform)
set(GAZELIGHT_FUZZ_hmd_profile_LIBS gazelight::hmd)
set(GAZELIGHT_FUZZ_trace_LIBS gazelight::hmd)
set(GAZELIGHT_FUZZ_bird_records_LIBS gazelight::hmd)
set(GAZELIGHT_FUZZ_usb_gazelight_report_LIBS gazelight::hmd)
set(GAZELIGHT_FUZZ_usb_wrap920_report_LIBS gazelight::hmd)
set(GAZELIGHT_FUZZ_video_yuyv_LIBS gazelight::platform)
set(GAZELIGHT_FUZZ_video_mjpeg_LIBS gazelight::platform)
# light-eval's request parser lives in the command's own source: the target runs the command.
list(APPEND GAZELIGHT_FUZZ_light_eval_SOURCES ${PROJECT_SOURCE_DIR}/apps/cmd_light_eval.cpp
     ${PROJECT_SOURCE_DIR}/apps/text_input.cpp)
set(GAZELIGHT_FUZZ_light_eval_LIBS gazelight::scene gazelight::lighting gazelight::platform)
set(GAZELIGHT_FUZZ_vdl_eval_LIBS gazelight::scene)
set(GAZELIGHT_FUZZ_display_spec_LIBS gazelight::platform)
set(GAZELIGHT_FUZZ_tracker_spec_LIBS gazelight::hmd)
