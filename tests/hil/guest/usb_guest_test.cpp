// USB tracker tests that run inside the HIL guest (Debian's kernel under QEMU): a configfs HID
// gadget on dummy_hcd plays a gazelight tracker (reports written to /dev/hidg0 by a thread of
// this program), and the libusb driver on the host side of the same kernel reads them: every
// report in order with the values written, through 20 unbinds/rebinds of the gadget (unplug and
// re-plug), and with short and corrupt reports counted rather than fatal.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <span>
#include <string>
#include <thread>
#include <vector>

#include "gazelight/hmd/tracking/usb_gazelight_report.hpp"
#include "gazelight/hmd/tracking/usb_tracker.hpp"

namespace gazelight::hil {
namespace {

namespace fs = std::filesystem;
using hmd::tracking::GazelightReportFields;
using hmd::tracking::NextResult;
using hmd::tracking::PoseSample;
using hmd::tracking::TrackerHealth;
using hmd::tracking::UsbTracker;

constexpr const char* kGadget = "/sys/kernel/config/usb_gadget/gazelight_tracker";
constexpr const char* kUdc = "dummy_udc.0";
constexpr const char* kHidg = "/dev/hidg0";
constexpr const char* kVendor = "1209";  // pid.codes test VID:PID
constexpr const char* kProduct = "0001";

// HID report descriptor: vendor page 0xFF00, report id 0x47 followed by 23 data bytes — the
// 24-byte gazelight report (docs/tracking.md).
constexpr std::uint8_t kReportDescriptor[] = {
    0x06, 0x00, 0xFF,  // Usage Page (vendor 0xFF00)
    0x09, 0x01,        // Usage (1)
    0xA1, 0x01,        // Collection (Application)
    0x85, 0x47,        //   Report ID (0x47)
    0x09, 0x01,        //   Usage (1)
    0x15, 0x00,        //   Logical Minimum (0)
    0x26, 0xFF, 0x00,  //   Logical Maximum (255)
    0x75, 0x08,        //   Report Size (8)
    0x95, 0x17,        //   Report Count (23)
    0x81, 0x02,        //   Input (Data, Variable, Absolute)
    0xC0,              // End Collection
};

std::string write_file(const std::string& path, const void* data, std::size_t size) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd < 0) return path + ": " + std::strerror(errno);
  const ssize_t n = ::write(fd, data, size);
  const int saved = errno;
  ::close(fd);
  if (n != static_cast<ssize_t>(size)) return path + ": write: " + std::strerror(saved);
  return {};
}

std::string write_text(const std::string& path, const std::string& text) {
  return write_file(path, text.data(), text.size());
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::string text;
  std::getline(in, text);
  return text;
}

bool wait_for(const std::function<bool()>& condition, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!condition()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

// The host-side sysfs name (bus path) of the gadget once it has enumerated, or "".
std::string host_device_path() {
  std::error_code error;
  for (const auto& entry : fs::directory_iterator("/sys/bus/usb/devices", error)) {
    const std::string dir = entry.path().string();
    if (read_text(dir + "/idVendor") == kVendor && read_text(dir + "/idProduct") == kProduct) {
      return entry.path().filename().string();
    }
  }
  return {};
}

std::string interface_driver(const std::string& device_path) {
  std::error_code error;
  const auto target = fs::read_symlink("/sys/bus/usb/devices/" + device_path + ":1.0/driver", error);
  return error ? std::string{} : target.filename().string();
}

// Creates the configfs HID gadget (once) and binds it to dummy_udc.0. Returns an error text.
std::string create_gadget() {
  if (!fs::exists("/sys/kernel/config/usb_gadget")) {
    // configfs is a module in Debian's kernel: it was not there when /init mounted filesystems.
    fs::create_directories("/sys/kernel/config");
    if (::mount("configfs", "/sys/kernel/config", "configfs", 0, nullptr) != 0 && errno != EBUSY) {
      return std::string("mount configfs: ") + std::strerror(errno);
    }
  }
  const std::string g = kGadget;
  std::error_code error;
  for (const char* dir :
       {"", "/strings/0x409", "/configs/c.1", "/configs/c.1/strings/0x409", "/functions/hid.usb0"}) {
    fs::create_directories(g + dir, error);
    if (error) return g + dir + ": " + error.message();
  }
  const std::pair<const char*, const char*> attributes[] = {
      {"/idVendor", "0x1209"},
      {"/idProduct", "0x0001"},
      {"/strings/0x409/manufacturer", "gazelight"},
      {"/strings/0x409/product", "gazelight HIL tracker"},
      {"/strings/0x409/serialnumber", "hil-0001"},
      {"/configs/c.1/strings/0x409/configuration", "tracker"},
      {"/configs/c.1/MaxPower", "100"},
      {"/functions/hid.usb0/protocol", "0"},
      {"/functions/hid.usb0/subclass", "0"},
      {"/functions/hid.usb0/report_length", "24"},
  };
  for (const auto& [file, value] : attributes) {
    if (std::string e = write_text(g + file, value); !e.empty()) return e;
  }
  if (std::string e =
          write_file(g + "/functions/hid.usb0/report_desc", kReportDescriptor, sizeof kReportDescriptor);
      !e.empty()) {
    return e;
  }
  if (!fs::exists(g + "/configs/c.1/hid.usb0")) {
    fs::create_symlink(g + "/functions/hid.usb0", g + "/configs/c.1/hid.usb0", error);
    if (error) return "link hid.usb0 into c.1: " + error.message();
  }
  return write_text(g + "/UDC", kUdc);
}

std::string unbind_gadget() {
  return write_text(std::string(kGadget) + "/UDC", "\n");
}

std::string bind_gadget() {
  return write_text(std::string(kGadget) + "/UDC", kUdc);
}

// The report for sequence number `n`: position (n, −n/2, 7) mm, a turn of n/10 degrees about +y.
GazelightReportFields fields_for(std::uint32_t n) {
  GazelightReportFields fields;
  fields.sequence = static_cast<std::uint16_t>(n);
  fields.device_time_us = n * 1000U;
  const double half = glm::radians(n * 0.1) / 2.0;
  fields.quaternion_wxyz = {std::cos(half), 0.0, std::sin(half), 0.0};
  fields.position_mm = {static_cast<double>(n), -std::floor(n / 2.0), 7.0};
  return fields;
}

// The sequence number a sample's position encodes, and whether everything else matches it.
bool matches(const PoseSample& sample, std::uint32_t n, std::string& why) {
  const auto f = fields_for(n);
  const glm::dvec3 expected_mm(f.position_mm[0], f.position_mm[1], f.position_mm[2]);
  if (glm::length(sample.position_m * 1000.0 - expected_mm) > 1e-9) {
    why = "position " + std::to_string(sample.position_m.x * 1000.0) + " mm, expected report " +
          std::to_string(n);
    return false;
  }
  const glm::dquat expected(f.quaternion_wxyz[0], f.quaternion_wxyz[1], f.quaternion_wxyz[2],
                            f.quaternion_wxyz[3]);
  const double error_deg = hmd::tracking::angle_between_deg(sample.orientation, expected);
  if (error_deg > 0.01) {  // Q14 quantisation: < 0.004°
    why = "orientation off by " + std::to_string(error_deg) + "° in report " + std::to_string(n);
    return false;
  }
  return true;
}

// Writes reports to /dev/hidg0, waiting (poll) at most `timeout` for the host to take each.
class HidgWriter {
 public:
  std::string open_device(std::chrono::milliseconds timeout) {
    if (!wait_for([] { return fs::exists(kHidg); }, timeout)) return std::string(kHidg) + " did not appear";
    fd_ = ::open(kHidg, O_RDWR | O_NONBLOCK | O_CLOEXEC);
    return fd_ < 0 ? std::string(kHidg) + ": " + std::strerror(errno) : std::string{};
  }
  ~HidgWriter() { close_device(); }
  HidgWriter() = default;
  HidgWriter(const HidgWriter&) = delete;
  HidgWriter& operator=(const HidgWriter&) = delete;

  void close_device() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }

  std::string write_report(std::span<const std::uint8_t> report, std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    std::string last_error = "the host took no report";
    for (;;) {
      const double started_s = hmd::tracking::monotonic_seconds();
      const ssize_t n = ::write(fd_, report.data(), report.size());
      if (n == static_cast<ssize_t>(report.size())) {
        last_write_s_ = started_s;
        return {};
      }
      if (n >= 0) return "short write to /dev/hidg0";
      // Until the host has configured the gadget the endpoint is disabled (ESHUTDOWN and the
      // like): the report was not queued, so trying again later loses nothing.
      if (errno != EAGAIN && errno != EINTR) last_error = std::strerror(errno);
      if (std::chrono::steady_clock::now() > deadline) {
        return "/dev/hidg0: " + last_error + " for " + std::to_string(timeout.count()) + " ms";
      }
      pollfd p{fd_, POLLOUT, 0};
      (void)::poll(&p, 1, 20);
    }
  }

  /// Monotonic seconds just before the write() that queued the last report.
  double last_write_s() const { return last_write_s_; }

 private:
  int fd_ = -1;
  double last_write_s_ = 0.0;
};

constexpr std::chrono::milliseconds kStepTimeout{5000};

// Reads samples until `count` have arrived, checking they are reports first … first+count−1.
void expect_reports(UsbTracker& tracker, std::uint32_t first, std::uint32_t count,
                    const std::function<void(std::uint32_t, const PoseSample&)>& on_sample = {}) {
  for (std::uint32_t n = first; n < first + count; ++n) {
    PoseSample sample;
    const NextResult result = tracker.next(sample, kStepTimeout);
    ASSERT_EQ(result, NextResult::sample)
        << "waiting for report " << n << " (health " << hmd::tracking::health_name(tracker.health())
        << ", disconnects " << tracker.counters().disconnects << ", reconnects "
        << tracker.counters().reconnects << "): " << tracker.last_problem();
    std::string why;
    ASSERT_TRUE(matches(sample, n, why)) << why;
    if (on_sample) on_sample(n, sample);
  }
}

class UsbHidGadget : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const auto started = std::chrono::steady_clock::now();
    setup_error_ = create_gadget();
    if (setup_error_.empty() &&
        !wait_for([] { return !host_device_path().empty(); }, std::chrono::milliseconds(10000))) {
      setup_error_ = "the gadget did not enumerate on the host side within 10 s";
    }
    std::printf("usb guest: gadget enumerated as %s in %.2f s\n", host_device_path().c_str(),
                std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
  }
  void SetUp() override { ASSERT_TRUE(setup_error_.empty()) << setup_error_; }

  static std::string setup_error_;
};
std::string UsbHidGadget::setup_error_;

TEST_F(UsbHidGadget, EveryReportInOrderAcross20UnplugsAndReplugs) {
  const std::string path = host_device_path();
  ASSERT_TRUE(wait_for([&] { return interface_driver(path) == "usbhid"; }, std::chrono::milliseconds(5000)))
      << "usbhid did not bind to " << path << ":1.0 (driver '" << interface_driver(path) << "')";

  auto config = hmd::tracking::parse_usb_tracker_spec("1209:0001");
  ASSERT_TRUE(config);
  auto opened = UsbTracker::open(*config);
  ASSERT_TRUE(opened) << opened.error().message;
  auto tracker = std::move(opened.value());
  EXPECT_NE(tracker->device_description().find("usbhid detached"), std::string::npos)
      << tracker->device_description();
  EXPECT_EQ(interface_driver(path), "usbfs");  // claimed through libusb now, not usbhid
  std::printf("usb guest: %s\n", tracker->device_description().c_str());

  // 400 reports, then 20 times: unplug (unbind the gadget), re-plug (bind it), 40 more reports.
  // The sequence runs on through every gap: nothing may be lost but the time the cable was out.
  constexpr std::uint32_t kFirst = 400;
  constexpr int kCycles = 20;
  constexpr std::uint32_t kPerCycle = 40;
  constexpr std::uint32_t kTotal = kFirst + kCycles * kPerCycle;
  const auto segment_start = [](int cycle) { return cycle == 0 ? 0U : kFirst + (cycle - 1) * kPerCycle; };
  const auto segment_end = [](int cycle) { return cycle == 0 ? kFirst : kFirst + cycle * kPerCycle; };
  std::atomic<int> replugged{0};  // the last cycle whose re-plug is done; kCycles + 1 releases the writer
  std::string writer_error;
  // write() → pose available (the sample's arrival stamp), per report: the USB path's latency.
  std::vector<std::atomic<double>> written_at(kTotal);
  std::vector<double> arrived_at(kTotal, 0.0);
  std::vector<bool> first_after_plug(kTotal, false);
  const auto note_arrival = [&](std::uint32_t n, const PoseSample& sample) { arrived_at[n] = sample.time_s; };
  std::thread writer_thread([&] {
    HidgWriter hidg;
    for (int cycle = 0; cycle <= kCycles && writer_error.empty(); ++cycle) {
      if (cycle > 0) {
        hidg.close_device();  // the gadget is unbound and bound again meanwhile
        while (replugged.load() < cycle) std::this_thread::sleep_for(std::chrono::milliseconds(5));
        if (replugged.load() > kCycles) break;  // released: the test gave up
      }
      writer_error = hidg.open_device(kStepTimeout);
      for (std::uint32_t n = segment_start(cycle); n < segment_end(cycle) && writer_error.empty(); ++n) {
        writer_error = hidg.write_report(hmd::tracking::encode_gazelight_report(fields_for(n)), kStepTimeout);
        written_at[n].store(hidg.last_write_s());
      }
    }
  });
  // Whatever happens below, the writer is released and joined (its writes give up after 5 s).
  struct JoinOnExit {
    std::thread& thread;
    std::atomic<int>& release;
    const std::string& error;
    ~JoinOnExit() {
      release.store(kCycles + 1);
      if (thread.joinable()) thread.join();
      if (!error.empty()) std::printf("usb guest: writer: %s\n", error.c_str());
    }
  } join_writer{writer_thread, replugged, writer_error};

  const auto started = std::chrono::steady_clock::now();
  ASSERT_NO_FATAL_FAILURE(expect_reports(*tracker, 0, kFirst, note_arrival));
  const double first_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  EXPECT_EQ(tracker->health(), TrackerHealth::ok);

  std::vector<double> gaps_s;
  for (int cycle = 1; cycle <= kCycles; ++cycle) {
    // Unplug: the gadget leaves the bus; the driver notices and says so.
    ASSERT_EQ(unbind_gadget(), "");
    const auto unplug_time = std::chrono::steady_clock::now();
    EXPECT_TRUE(wait_for([&] { return tracker->health() == TrackerHealth::reconnecting; }, kStepTimeout))
        << "cycle " << cycle << ": health " << hmd::tracking::health_name(tracker->health());
    // Depending on timing the kernel first fails the queued transfers (EPROTO) or reports the device
    // gone at once; both end the connection with one of these messages.
    const std::string problem = tracker->last_problem();
    EXPECT_TRUE(problem.find("the device was unplugged") != std::string::npos ||
                problem.find("the device stopped responding") != std::string::npos)
        << problem;
    EXPECT_EQ(tracker->counters().disconnects, static_cast<std::uint64_t>(cycle));
    // Re-plug: bind again; the writer reopens /dev/hidg0 and continues the sequence.
    ASSERT_EQ(bind_gadget(), "");
    replugged.store(cycle);
    ASSERT_NO_FATAL_FAILURE(expect_reports(*tracker, segment_start(cycle), 1)) << "cycle " << cycle;
    first_after_plug[segment_start(cycle)] = true;
    gaps_s.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - unplug_time).count());
    ASSERT_NO_FATAL_FAILURE(expect_reports(*tracker, segment_start(cycle) + 1, kPerCycle - 1, note_arrival))
        << "cycle " << cycle;
    EXPECT_EQ(tracker->counters().reconnects, static_cast<std::uint64_t>(cycle));
  }
  writer_thread.join();
  EXPECT_EQ(writer_error, "");
  std::vector<double> latencies_ms;
  for (std::uint32_t n = 0; n < kTotal; ++n) {
    if (!first_after_plug[n]) latencies_ms.push_back((arrived_at[n] - written_at[n].load()) * 1000.0);
  }
  std::sort(latencies_ms.begin(), latencies_ms.end());
  std::sort(gaps_s.begin(), gaps_s.end());
  std::printf(
      "usb guest: write() to pose available: p50 %.3f ms, p99 %.3f ms, max %.3f ms (%zu reports, TCG)\n",
      latencies_ms[latencies_ms.size() / 2], latencies_ms[latencies_ms.size() * 99 / 100],
      latencies_ms.back(), latencies_ms.size());

  EXPECT_EQ(tracker->health(), TrackerHealth::ok);
  const auto counters = tracker->counters();
  const auto usb = tracker->usb_counters();
  EXPECT_EQ(counters.samples, kTotal);
  EXPECT_EQ(counters.rejected_records, 0U);
  EXPECT_EQ(counters.framing_faults, 0U);  // no sequence gap
  EXPECT_EQ(usb.lost_reports, 0U);
  EXPECT_EQ(counters.disconnects, static_cast<std::uint64_t>(kCycles));
  EXPECT_EQ(counters.reconnects, static_cast<std::uint64_t>(kCycles));
  EXPECT_EQ(counters.dropped_samples, 0U);
  std::printf(
      "usb guest: %u reports in %.2f s (%.0f/s) before the first unplug; %d unplugs and re-plugs, %u reports "
      "after each; unplug to first report after re-plug: median %.2f s, max %.2f s; zero-length transfers "
      "skipped %llu, io errors %llu\n",
      kFirst, first_s, kFirst / first_s, kCycles, kPerCycle, gaps_s[gaps_s.size() / 2], gaps_s.back(),
      static_cast<unsigned long long>(usb.zero_length_transfers),
      static_cast<unsigned long long>(counters.io_errors));

  // Closing releases the interface: usbhid is bound again.
  const std::string path_after = host_device_path();
  tracker.reset();
  EXPECT_TRUE(
      wait_for([&] { return interface_driver(path_after) == "usbhid"; }, std::chrono::milliseconds(3000)))
      << "usbhid was not re-attached to " << path_after << ":1.0 (driver '" << interface_driver(path_after)
      << "')";
}

TEST_F(UsbHidGadget, ShortAndCorruptReportsAreCountedAndAStallIsReported) {
  // Opened by bus path this time.
  const std::string path = host_device_path();
  ASSERT_FALSE(path.empty());
  auto config = hmd::tracking::parse_usb_tracker_spec(path + ",stall_ms=200");
  ASSERT_TRUE(config) << config.error().message;
  auto opened = UsbTracker::open(*config);
  ASSERT_TRUE(opened) << opened.error().message;
  auto tracker = std::move(opened.value());

  HidgWriter hidg;
  ASSERT_EQ(hidg.open_device(kStepTimeout), "");
  ASSERT_EQ(hidg.write_report(hmd::tracking::encode_gazelight_report(fields_for(1000)), kStepTimeout), "");
  ASSERT_NO_FATAL_FAILURE(expect_reports(*tracker, 1000, 1));

  const auto good = hmd::tracking::encode_gazelight_report(fields_for(1001));
  ASSERT_EQ(hidg.write_report(std::span<const std::uint8_t>(good.data(), 10), kStepTimeout), "");  // short
  auto wrong_id = good;
  wrong_id[0] = 0x01;
  ASSERT_EQ(hidg.write_report(wrong_id, kStepTimeout), "");
  ASSERT_EQ(hidg.write_report(good, kStepTimeout), "");
  ASSERT_NO_FATAL_FAILURE(expect_reports(*tracker, 1001, 1));
  EXPECT_EQ(tracker->counters().rejected_records, 2U);
  EXPECT_NE(tracker->last_problem().find("report id 1"), std::string::npos) << tracker->last_problem();

  // Silence: stalled after 200 ms, counted; the next report makes it ok again.
  EXPECT_TRUE(
      wait_for([&] { return tracker->health() == TrackerHealth::stalled; }, std::chrono::milliseconds(3000)));
  EXPECT_EQ(tracker->counters().stalls, 1U);
  ASSERT_EQ(hidg.write_report(hmd::tracking::encode_gazelight_report(fields_for(1003)), kStepTimeout), "");
  ASSERT_NO_FATAL_FAILURE(expect_reports(*tracker, 1003, 1));
  EXPECT_EQ(tracker->health(), TrackerHealth::ok);
  // 1002 never came: one gap, one lost report.
  EXPECT_EQ(tracker->counters().framing_faults, 1U);
  EXPECT_EQ(tracker->usb_counters().lost_reports, 1U);
}

}  // namespace
}  // namespace gazelight::hil
