#include "hil_channel.hpp"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>

namespace gazelight::hil {

namespace {

int open_channel() {
  static int fd = -1;
  if (fd >= 0) return fd;
  fd = open("/dev/ttyS1", O_RDWR | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) return -1;
  termios tio{};
  tcgetattr(fd, &tio);
  cfmakeraw(&tio);
  tcsetattr(fd, TCSANOW, &tio);
  tcflush(fd, TCIOFLUSH);
  return fd;
}

}  // namespace

Status request_screendump(const std::string& name, const std::string& device) {
  const int fd = open_channel();
  if (fd < 0) return Error{std::string("HIL channel /dev/ttyS1: ") + std::strerror(errno)};
  const std::string request = "@hil screendump " + name + (device.empty() ? "" : " " + device) + "\n";
  if (write(fd, request.data(), request.size()) != static_cast<ssize_t>(request.size())) {
    return Error{"HIL channel: write failed"};
  }
  std::string line;
  for (;;) {
    pollfd waiter{fd, POLLIN, 0};
    if (poll(&waiter, 1, 20000) <= 0)
      return Error{"HIL channel: no answer to screendump " + name + " in 20 s"};
    char c = 0;
    if (read(fd, &c, 1) != 1) continue;
    if (c != '\n') {
      line += c;
      continue;
    }
    if (line == "@ok " + name) return {};
    if (line.rfind("@error " + name, 0) == 0) return Error{"host: " + line};
    line.clear();
  }
}

std::string find_framebuffer(const std::string& name_part) {
  // The lowest-numbered match: with two bochs cards, fb0 is the console's.
  for (int number = 0; number < 32; ++number) {
    const std::string node = "fb" + std::to_string(number);
    std::ifstream in("/sys/class/graphics/" + node + "/name");
    std::string name;
    if (!std::getline(in, name)) continue;
    if (name.find(name_part) != std::string::npos) return "/dev/" + node;
  }
  return "";
}

}  // namespace gazelight::hil
