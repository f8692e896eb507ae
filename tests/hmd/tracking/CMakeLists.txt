# Head tracking: pure code (records, traces, prediction) and the Flock of Birds driver against the
# bird emulator on real pseudo-terminals (label pty). The serial port itself is tested in
# tests/platform, the `gazelight track` command in tests/apps.
gazelight_add_test(tracking_test
  SOURCES flock_records_test.cpp pose_test.cpp prediction_test.cpp trace_test.cpp
  LIBS gazelight::hmd
  LABELS tracking)

gazelight_add_test(tracking_pty_test
  SOURCES flock_driver_test.cpp
  LIBS gazelight::platform gazelight::hmd gazelight_bird_emulator
  LABELS "tracking;pty")
# Out of the unity batch (GAZELIGHT_UNITY_TESTS): batched, GCC 12 -O3 reports a false -Wrestrict in
# the std::string code of its test-name generator that it does not report for the file alone.
set_source_files_properties(flock_driver_test.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)

# USB trackers: the report decoders and the IMU filter (pure), `usb:` specs and the missing-device
# errors of the driver and the CLI. The driver against a real gadget runs in tests/hil (usb guest).
gazelight_add_test(tracking_usb_test
  SOURCES usb_reports_test.cpp usb_imu_filter_test.cpp usb_tracker_test.cpp
  LIBS gazelight::hmd gazelight_test_cli
  LABELS "tracking;usb")
add_dependencies(tracking_usb_test gazelight)
target_compile_definitions(tracking_usb_test PRIVATE GAZELIGHT_CLI="${GAZELIGHT_CLI_FOR_TESTS}")
