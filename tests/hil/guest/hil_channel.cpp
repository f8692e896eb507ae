#include "hil_channel.hpp"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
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

Status request_screendump(const std::string& name) {
  const int fd = open_channel();
  if (fd < 0) return Error{std::string("HIL channel /dev/ttyS1: ") + std::strerror(errno)};
  const std::string request = "@hil screendump " + name + "\n";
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
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator("/sys/class/graphics", ec)) {
    const std::string node = entry.path().filename().string();
    if (node.rfind("fb", 0) != 0 || node == "fbcon") continue;
    std::ifstream in(entry.path() / "name");
    std::string name;
    std::getline(in, name);
    if (name.find(name_part) != std::string::npos) return "/dev/" + node;
  }
  return "";
}

}  // namespace gazelight::hil
