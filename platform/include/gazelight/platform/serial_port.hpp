// A serial port (or pseudo-terminal) in raw 8N1 mode without flow control. Every read and write
// takes a timeout (poll), so no call blocks forever.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

#include "gazelight/core/result.hpp"

namespace gazelight::platform {

class SerialPort {
 public:
  /// Opens `path` and configures it: raw, 8 data bits, no parity, 1 stop bit, no RTS/CTS or
  /// XON/XOFF, receiver on, modem status lines ignored (CLOCAL), `baud` in both directions.
  /// Fails naming the device: missing, permission, not a terminal, unsupported baud rate.
  static Result<SerialPort> open(const std::string& path, int baud);

  SerialPort(SerialPort&& other) noexcept;
  SerialPort& operator=(SerialPort&& other) noexcept;
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;
  ~SerialPort();

  /// Sets (true) or clears the RTS line. Pseudo-terminals and some USB adapters have no modem
  /// lines: then this fails and rts_supported() turns false.
  Status set_rts(bool asserted);
  bool rts_supported() const { return rts_supported_; }

  /// Reads what is available, waiting up to `timeout` for the first byte. Returns 0 on timeout.
  /// Fails on an I/O error or hang-up (device unplugged, other end of a pty closed).
  Result<std::size_t> read(std::span<std::uint8_t> buffer, std::chrono::milliseconds timeout);
  /// Writes all bytes, waiting up to `timeout` in total for room in the output buffer.
  Status write_all(std::span<const std::uint8_t> bytes, std::chrono::milliseconds timeout);
  /// Throws away received bytes not yet read.
  Status discard_input();
  /// Closes the device now (after a hang-up, so a re-plugged one can be opened); every later call
  /// fails until a newly opened port is assigned.
  void close();
  bool is_open() const { return fd_ >= 0; }

  const std::string& path() const { return path_; }
  int baud() const { return baud_; }

 private:
  SerialPort(int fd, std::string path, int baud);

  int fd_ = -1;
  std::string path_;
  int baud_ = 0;
  bool rts_supported_ = true;
};

}  // namespace gazelight::platform
