#include "gazelight/platform/serial_port.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

#include "errno_message.hpp"

namespace gazelight::platform {
namespace {

bool baud_constant(int baud, speed_t& out) {
  switch (baud) {
    case 2400:
      out = B2400;
      return true;
    case 4800:
      out = B4800;
      return true;
    case 9600:
      out = B9600;
      return true;
    case 19200:
      out = B19200;
      return true;
    case 38400:
      out = B38400;
      return true;
    case 57600:
      out = B57600;
      return true;
    case 115200:
      out = B115200;
      return true;
    case 230400:
      out = B230400;
      return true;
    default:
      return false;
  }
}

using Clock = std::chrono::steady_clock;

int remaining_ms(Clock::time_point deadline) {
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
  return left > 0 ? static_cast<int>(left) : 0;
}

}  // namespace

SerialPort::SerialPort(int fd, std::string path, int baud) : fd_(fd), path_(std::move(path)), baud_(baud) {}

SerialPort::SerialPort(SerialPort&& other) noexcept
    : fd_(std::exchange(other.fd_, -1)),
      path_(std::move(other.path_)),
      baud_(other.baud_),
      rts_supported_(other.rts_supported_) {}

SerialPort& SerialPort::operator=(SerialPort&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = std::exchange(other.fd_, -1);
    path_ = std::move(other.path_);
    baud_ = other.baud_;
    rts_supported_ = other.rts_supported_;
  }
  return *this;
}

SerialPort::~SerialPort() {
  close();
}

void SerialPort::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

Result<SerialPort> SerialPort::open(const std::string& path, int baud) {
  speed_t speed = 0;
  if (!baud_constant(baud, speed)) {
    return Error{path + ": unsupported baud rate " + std::to_string(baud) +
                 " (use 2400, 4800, 9600, 19200, 38400, 57600, 115200 or 230400)"};
  }
  // Non-blocking: open must not wait for carrier, and reads/writes are paced by poll().
  const int fd = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return Error{path + ": cannot open serial device: " + errno_message()};
  SerialPort port(fd, path, baud);
  if (!::isatty(fd)) return Error{path + ": not a serial device (not a terminal)"};

  termios tio{};
  if (::tcgetattr(fd, &tio) != 0) return Error{path + ": cannot read terminal settings: " + errno_message()};
  ::cfmakeraw(&tio);
  tio.c_cflag &= ~static_cast<tcflag_t>(CSIZE | PARENB | CSTOPB | CRTSCTS);
  tio.c_cflag |= CS8 | CLOCAL | CREAD;
  tio.c_iflag &= ~static_cast<tcflag_t>(IXON | IXOFF | IXANY);
  tio.c_cc[VMIN] = 0;
  tio.c_cc[VTIME] = 0;
  if (::cfsetispeed(&tio, speed) != 0 || ::cfsetospeed(&tio, speed) != 0) {
    return Error{path + ": cannot set baud rate " + std::to_string(baud) + ": " + errno_message()};
  }
  if (::tcsetattr(fd, TCSANOW, &tio) != 0)
    return Error{path + ": cannot apply terminal settings: " + errno_message()};
  ::tcflush(fd, TCIOFLUSH);
  return port;
}

Status SerialPort::set_rts(bool asserted) {
  int bits = TIOCM_RTS;
  if (::ioctl(fd_, asserted ? TIOCMBIS : TIOCMBIC, &bits) != 0) {
    const int err = errno;
    if (err == ENOTTY || err == EINVAL) rts_supported_ = false;
    return Error{path_ + ": cannot " + std::string(asserted ? "set" : "clear") +
                 " RTS: " + std::strerror(err)};
  }
  return {};
}

Result<std::size_t> SerialPort::read(std::span<std::uint8_t> buffer, std::chrono::milliseconds timeout) {
  if (fd_ < 0) return Error{path_ + ": the port is closed"};
  const auto deadline = Clock::now() + timeout;
  for (;;) {
    pollfd pfd{fd_, POLLIN, 0};
    const int ready = ::poll(&pfd, 1, remaining_ms(deadline));
    if (ready < 0) {
      if (errno == EINTR) continue;
      return Error{path_ + ": poll failed: " + errno_message()};
    }
    if (ready == 0) return std::size_t{0};
    if ((pfd.revents & POLLIN) == 0 && (pfd.revents & (POLLHUP | POLLERR | POLLNVAL)) != 0) {
      return Error{path_ + ": device hung up (unplugged, or the other end closed)"};
    }
    const ssize_t n = ::read(fd_, buffer.data(), buffer.size());
    if (n > 0) return static_cast<std::size_t>(n);
    if (n == 0) {
      // Readable but nothing to read: end of file, which a terminal reports after a hang-up.
      if ((pfd.revents & (POLLHUP | POLLERR)) != 0) {
        return Error{path_ + ": device hung up (unplugged, or the other end closed)"};
      }
      if (remaining_ms(deadline) == 0) return std::size_t{0};
      continue;
    }
    if (errno == EAGAIN || errno == EINTR) continue;
    return Error{path_ + ": read failed: " + errno_message()};
  }
}

Status SerialPort::write_all(std::span<const std::uint8_t> bytes, std::chrono::milliseconds timeout) {
  if (fd_ < 0) return Error{path_ + ": the port is closed"};
  const auto deadline = Clock::now() + timeout;
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno != EAGAIN && errno != EINTR)
      return Error{path_ + ": write failed: " + errno_message()};
    pollfd pfd{fd_, POLLOUT, 0};
    const int ready = ::poll(&pfd, 1, remaining_ms(deadline));
    if (ready == 0) {
      return Error{path_ + ": write timed out after " + std::to_string(timeout.count()) + " ms (" +
                   std::to_string(done) + " of " + std::to_string(bytes.size()) + " bytes sent)"};
    }
    if (ready < 0 && errno != EINTR) return Error{path_ + ": poll failed: " + errno_message()};
  }
  return {};
}

Status SerialPort::discard_input() {
  if (::tcflush(fd_, TCIFLUSH) != 0) return Error{path_ + ": cannot flush input: " + errno_message()};
  return {};
}

}  // namespace gazelight::platform
