pkg_check_modules(LIBUSB REQUIRED IMPORTED_TARGET libusb-1.0)  # USB trackers (src/tracking/usb_connection.cpp)
gazelight_add_module(hmd
  SOURCES src/camera.cpp
          src/profile.cpp src/stereo_rig.cpp src/sync_code.cpp src/presenter.cpp src/presenter_placed_eyes.cpp
          src/presenter_frame_sequential.cpp
          src/tracking/flock_of_birds_records.cpp src/tracking/pose.cpp src/tracking/prediction.cpp
          src/tracking/replay_tracker.cpp src/tracking/mouse_look.cpp src/tracking/flock_of_birds_tracker.cpp src/tracking/sample_channel.cpp src/tracking/trace.cpp
          src/tracking/imu_complementary_filter.cpp src/tracking/usb_gazelight_report.cpp
          src/tracking/usb_wrap920_report.cpp src/tracking/usb_tracker_spec.cpp src/tracking/usb_connection.cpp
          src/tracking/usb_tracker.cpp src/tracking/source_options.cpp
  PUBLIC_DEPS glm::glm gazelight::core gazelight::raster gazelight::platform Threads::Threads
  PRIVATE_DEPS nlohmann_json::nlohmann_json PkgConfig::LIBUSB)
