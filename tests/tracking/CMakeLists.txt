# Head tracking: pure code (records, traces, prediction) and the Flock of Birds driver against the
# bird emulator on real pseudo-terminals (label pty), plus the `gazelight track` command.
gazelight_add_test(tracking_test
  SOURCES flock_records_test.cpp pose_test.cpp prediction_test.cpp trace_test.cpp
  LIBS gazelight::hmd
  LABELS tracking)

gazelight_add_test(tracking_pty_test
  SOURCES flock_driver_test.cpp serial_port_test.cpp track_command_test.cpp
  LIBS gazelight::platform gazelight::hmd gazelight_bird_emulator nlohmann_json::nlohmann_json
  LABELS "tracking;pty")
add_dependencies(tracking_pty_test gazelight)
target_compile_definitions(tracking_pty_test PRIVATE GAZELIGHT_CLI="$<TARGET_FILE:gazelight>")
