// SerialPort on a real pseudo-terminal: bounded reads, writes, no RTS line, hang-up detection.
#include <gtest/gtest.h>

#include <pty.h>
#include <unistd.h>

#include <array>
#include <string>

#include "gazelight/platform/serial_port.hpp"

namespace gazelight::platform {
namespace {

struct Pty {
  int master = -1;
  int slave = -1;
  std::string path;
  Pty() {
    std::array<char, 128> name{};
    if (::openpty(&master, &slave, name.data(), nullptr, nullptr) == 0) path = name.data();
  }
  ~Pty() {
    if (master >= 0) ::close(master);
    if (slave >= 0) ::close(slave);
  }
  Pty(const Pty&) = delete;
  Pty& operator=(const Pty&) = delete;
};

TEST(SerialPort, ReadTimesOutAndReadsWhatArrives) {
  Pty pty;
  ASSERT_FALSE(pty.path.empty());
  auto port = SerialPort::open(pty.path, 38400);
  ASSERT_TRUE(port) << port.error().message;
  std::array<std::uint8_t, 16> buffer{};
  auto n = port->read(buffer, std::chrono::milliseconds(20));
  ASSERT_TRUE(n);
  EXPECT_EQ(*n, 0u);  // nothing sent: returns after the timeout

  const std::uint8_t bytes[] = {0x80, 0x0A, 0xFF, 0x11};  // raw: no bit stripped, nothing translated
  ASSERT_EQ(::write(pty.master, bytes, sizeof bytes), 4);
  std::size_t got = 0;
  for (int i = 0; i < 50 && got < 4; ++i) {
    auto r = port->read(std::span<std::uint8_t>(buffer).subspan(got), std::chrono::milliseconds(100));
    ASSERT_TRUE(r);
    got += *r;
  }
  ASSERT_EQ(got, 4u);
  EXPECT_EQ(buffer[0], 0x80);
  EXPECT_EQ(buffer[1], 0x0A);
  EXPECT_EQ(buffer[2], 0xFF);

  const std::uint8_t command[] = {'B', 0x0D};
  ASSERT_TRUE(port->write_all(command, std::chrono::milliseconds(100)));
  std::array<std::uint8_t, 4> echo{};
  std::size_t echoed = 0;
  for (int i = 0; i < 50 && echoed < 2; ++i) {
    const ssize_t r = ::read(pty.master, echo.data() + echoed, echo.size() - echoed);
    if (r > 0) echoed += static_cast<std::size_t>(r);
  }
  EXPECT_EQ(echo[0], 'B');
  EXPECT_EQ(echo[1], 0x0D);  // no CR/LF translation on output
}

TEST(SerialPort, PtyHasNoRtsLine) {
  Pty pty;
  auto port = SerialPort::open(pty.path, 9600);
  ASSERT_TRUE(port);
  const Status status = port->set_rts(true);
  EXPECT_FALSE(status);
  EXPECT_FALSE(port->rts_supported());
  EXPECT_NE(status.error().message.find(pty.path), std::string::npos);
}

TEST(SerialPort, HangUpIsAnErrorNotAHang) {
  Pty pty;
  auto port = SerialPort::open(pty.path, 38400);
  ASSERT_TRUE(port);
  ::close(pty.master);
  pty.master = -1;
  std::array<std::uint8_t, 8> buffer{};
  auto n = port->read(buffer, std::chrono::milliseconds(1000));
  ASSERT_FALSE(n);
  EXPECT_NE(n.error().message.find(pty.path), std::string::npos) << n.error().message;
}

}  // namespace
}  // namespace gazelight::platform
