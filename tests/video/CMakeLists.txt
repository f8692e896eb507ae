gazelight_add_test(video_tests
  SOURCES yuv_convert_test.cpp mjpeg_decode_test.cpp frame_exchange_test.cpp v4l2_errors_test.cpp
  LIBS gazelight::platform PkgConfig::STB Threads::Threads
  LABELS video)
