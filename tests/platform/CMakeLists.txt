# Platform tests: the display backends' pixel conversion, PNG sink, pacer and mode lines (label hmd),
# video capture and output without a device (label video), and serial ports on real
# pseudo-terminals (labels tracking, pty). The real V4L2 and display devices are tested in the
# QEMU guest (tests/hil).
gazelight_add_test(display_tests
  SOURCES display_convert_test.cpp display_png_test.cpp display_pacer_test.cpp modeline_test.cpp
  LIBS gazelight::platform gazelight_test_support
  LABELS hmd)

gazelight_add_test(video_tests
  SOURCES yuv_convert_test.cpp mjpeg_decode_test.cpp frame_exchange_test.cpp v4l2_errors_test.cpp
  LIBS gazelight::platform ${GAZELIGHT_STB} Threads::Threads
  LABELS video)

gazelight_add_test(serial_port_test SOURCES serial_port_test.cpp LIBS gazelight::platform LABELS "tracking;pty")

# The CLI's file reader and writer and its JSON text parser (file_input.hpp, file_output.hpp,
# json_text.hpp): limits, devices, FIFOs, symbolic link loops, inputs never replaced.
gazelight_add_test(file_io_test SOURCES file_io_test.cpp LIBS gazelight::platform GTest::gmock Threads::Threads
                   LABELS io)
