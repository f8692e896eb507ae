#include "bird_emulator.hpp"

#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstring>

namespace gazelight::tools {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A 14-bit value (−8192 … 8191) as the bird sends it: least significant byte first, 7 bits per byte
// (so the decoder's int16 word is the value times 4).
void put_word(std::vector<std::uint8_t>& out, double scaled) {
  const long value = std::clamp(std::lround(scaled * 8192.0), -8192L, 8191L);
  const auto bits = static_cast<unsigned long>(value) & 0x3FFFu;
  out.push_back(static_cast<std::uint8_t>(bits & 0x7Fu));
  out.push_back(static_cast<std::uint8_t>((bits >> 7) & 0x7Fu));
}

struct Trig {
  double ca, sa, ce, se, cr, sr;
};

Trig trig(const glm::dvec3& angles_deg, double factor) {
  const double a = angles_deg.x * kPi / 180.0 * factor;
  const double e = angles_deg.y * kPi / 180.0 * factor;
  const double r = angles_deg.z * kPi / 180.0 * factor;
  return {std::cos(a), std::sin(a), std::cos(e), std::sin(e), std::cos(r), std::sin(r)};
}

bool has_position(std::uint8_t command) {
  return command == 'V' || command == 'Y' || command == 'Z' || command == ']';
}

constexpr std::string_view kChatter = "$GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,*47\r\n";

}  // namespace

EmulatedPose default_emulated_pose(int address, std::uint64_t index) {
  const double i = static_cast<double>(index % 4096);
  const double a = static_cast<double>(address);
  EmulatedPose pose;
  // Distinct positions per index (x walks in 0.31-inch steps), angles sweeping their ranges.
  pose.position_in = {-30.0 + std::fmod(0.31 * i + 3.0 * a, 60.0), 12.0 * std::sin(0.05 * i + a),
                      -8.0 + 10.0 * std::cos(0.037 * i)};
  pose.angles_deg = {170.0 * std::sin(0.021 * i + 0.5 * a), 80.0 * std::sin(0.013 * i + 0.3),
                     150.0 * std::cos(0.017 * i)};
  return pose;
}

std::unique_ptr<BirdEmulator> BirdEmulator::start(BirdEmulatorOptions options, std::string* error) {
  if (!options.pose_source) options.pose_source = default_emulated_pose;
  options.bird_count = std::clamp(options.bird_count, 1, 14);
  auto emulator = std::make_unique<BirdEmulator>(std::move(options), -1, -1, std::string());
  if (!emulator->open_pair(error)) return nullptr;
  emulator->start_thread();
  return emulator;
}

BirdEmulator::BirdEmulator(BirdEmulatorOptions options, int master_fd, int slave_fd, std::string device_path)
    : options_(std::move(options)),
      master_fd_(master_fd),
      slave_fd_(slave_fd),
      device_path_(std::move(device_path)),
      birds_(static_cast<std::size_t>(options_.bird_count)) {
  for (Bird& bird : birds_) bird.full_scale_inches = options_.extended_range ? 144.0 : 36.0;
}

BirdEmulator::~BirdEmulator() {
  unplug();
}

bool BirdEmulator::open_pair(std::string* error) {
  int master = -1;
  int slave = -1;
  std::array<char, 128> name{};
  if (::openpty(&master, &slave, name.data(), nullptr, nullptr) != 0) {
    if (error != nullptr) *error = std::string("openpty failed: ") + std::strerror(errno);
    return false;
  }
  // Raw from the start, so nothing echoes or translates before the driver configures the port.
  termios tio{};
  ::tcgetattr(slave, &tio);
  ::cfmakeraw(&tio);
  ::tcsetattr(slave, TCSANOW, &tio);
  ::fcntl(master, F_SETFL, ::fcntl(master, F_GETFL) | O_NONBLOCK);
  ::fcntl(master, F_SETFD, FD_CLOEXEC);
  ::fcntl(slave, F_SETFD, FD_CLOEXEC);
  master_fd_ = master;
  slave_fd_ = slave;
  device_path_ = name.data();
  if (!options_.link_path.empty()) {
    // Replace the link in one step: a driver polling the path never sees it missing half-way.
    const std::string temporary = options_.link_path + ".new";
    ::unlink(temporary.c_str());
    if (::symlink(device_path_.c_str(), temporary.c_str()) != 0 ||
        ::rename(temporary.c_str(), options_.link_path.c_str()) != 0) {
      if (error != nullptr) *error = options_.link_path + ": cannot link to the pty: " + std::strerror(errno);
      return false;
    }
  }
  return true;
}

void BirdEmulator::start_thread() {
  {
    const std::lock_guard lock(mutex_);
    stop_ = false;
  }
  thread_ = std::thread([this] { run(); });
}

void BirdEmulator::stop_thread() {
  {
    const std::lock_guard lock(mutex_);
    stop_ = true;
  }
  if (thread_.joinable()) thread_.join();
}

void BirdEmulator::unplug() {
  stop_thread();
  if (!options_.link_path.empty()) ::unlink(options_.link_path.c_str());
  if (master_fd_ >= 0) ::close(master_fd_);
  if (slave_fd_ >= 0) ::close(slave_fd_);
  master_fd_ = -1;
  slave_fd_ = -1;
}

bool BirdEmulator::replug(std::string* error) {
  unplug();
  {
    const std::lock_guard lock(mutex_);
    ++connection_;
    pending_.clear();  // a command cut by the pull is gone with the line
    addressed_ = 0;
  }
  if (!open_pair(error)) return false;
  start_thread();
  return true;
}

void BirdEmulator::inject_garbage(std::vector<std::uint8_t> bytes) {
  const std::lock_guard lock(mutex_);
  garbage_.insert(garbage_.end(), bytes.begin(), bytes.end());
}

void BirdEmulator::drop_bytes_from_next_record(std::size_t offset, std::size_t count) {
  const std::lock_guard lock(mutex_);
  drop_offset_ = offset;
  drop_count_ = count;
}

void BirdEmulator::set_stalled(bool stalled) {
  const std::lock_guard lock(mutex_);
  stalled_ = stalled;
}

std::vector<SentRecord> BirdEmulator::sent_records() const {
  const std::lock_guard lock(mutex_);
  return sent_;
}

std::vector<std::uint8_t> BirdEmulator::received_bytes() const {
  const std::lock_guard lock(mutex_);
  return received_;
}

bool BirdEmulator::streaming() const {
  const std::lock_guard lock(mutex_);
  return streaming_;
}

bool BirdEmulator::sleeping() const {
  const std::lock_guard lock(mutex_);
  return sleeping_;
}

bool BirdEmulator::group_mode() const {
  const std::lock_guard lock(mutex_);
  return group_mode_;
}

bool BirdEmulator::wait_for_records(std::size_t count, std::chrono::milliseconds timeout) const {
  std::unique_lock lock(mutex_);
  return changed_.wait_for(lock, timeout, [&] { return sent_.size() >= count; });
}

bool BirdEmulator::wait_for_sleep(std::chrono::milliseconds timeout) const {
  std::unique_lock lock(mutex_);
  return changed_.wait_for(lock, timeout, [&] { return sleeping_; });
}

void BirdEmulator::run() {
  using Clock = std::chrono::steady_clock;
  auto next_emit = Clock::now();
  std::array<std::uint8_t, 256> buffer{};
  for (;;) {
    int wait_ms = 5;
    {
      const std::lock_guard lock(mutex_);
      if (stop_) return;
      if (streaming_) {
        const auto now = Clock::now();
        if (now >= next_emit) {
          if (!stalled_) send_records();
          next_emit += options_.stream_period;
          if (next_emit < now) next_emit = now + options_.stream_period;  // do not burst after a stall
        }
        // milliseconds::rep is 64-bit everywhere; long is 32-bit on armhf.
        wait_ms = static_cast<int>(std::clamp<std::chrono::milliseconds::rep>(
            std::chrono::duration_cast<std::chrono::milliseconds>(next_emit - Clock::now()).count(), 0, 5));
      } else {
        next_emit = Clock::now();
      }
    }
    changed_.notify_all();
    pollfd pfd{master_fd_, POLLIN, 0};
    if (::poll(&pfd, 1, wait_ms) > 0 && (pfd.revents & POLLIN) != 0) {
      const ssize_t n = ::read(master_fd_, buffer.data(), buffer.size());
      if (n > 0) {
        const std::lock_guard lock(mutex_);
        handle_input(buffer.data(), static_cast<std::size_t>(n));
      }
    }
    changed_.notify_all();
  }
}

void BirdEmulator::handle_input(const std::uint8_t* bytes, std::size_t count) {
  received_.insert(received_.end(), bytes, bytes + count);
  if (options_.personality == EmulatorPersonality::silent) return;
  if (options_.personality == EmulatorPersonality::chatter) {
    write_out(std::vector<std::uint8_t>(kChatter.begin(), kChatter.end()));
    return;
  }
  pending_.insert(pending_.end(), bytes, bytes + count);
  while (!pending_.empty() && apply_next_command()) {
  }
}

bool BirdEmulator::apply_next_command() {
  const std::uint8_t command = pending_[0];
  std::size_t length = 1;
  if (command == 'L') length = 3;
  if (command == 'O') length = 2;
  if (command == 'P') {
    if (pending_.size() < 2) return false;
    length = pending_[1] == 3 ? 4 : 3;  // position scaling takes a word, the others one byte
  }
  if (pending_.size() < length) return false;
  const std::vector<std::uint8_t> args(pending_.begin() + 1, pending_.begin() + static_cast<long>(length));
  pending_.erase(pending_.begin(), pending_.begin() + static_cast<long>(length));

  if (command >= 0xF1 && command <= 0xFE) {
    addressed_ = command - 0xF0;
    return true;
  }
  const int address = addressed_ != 0 ? addressed_ : 1;
  addressed_ = 0;
  if (address > options_.bird_count) return true;  // nobody at that address
  Bird& bird = birds_[static_cast<std::size_t>(address - 1)];
  switch (command) {
    case 'B':  // POINT: stops streaming, answers one record (one per bird in group mode)
      streaming_ = false;
      sleeping_ = false;
      if (!stalled_) send_records();
      break;
    case '@':
      streaming_ = true;
      sleeping_ = false;
      break;
    case 'G':
      streaming_ = false;
      sleeping_ = true;
      break;
    case 'F':
      sleeping_ = false;
      break;
    case 'V':
    case 'W':
    case 'X':
    case '\\':
    case 'Y':
    case 'Z':
    case ']':
      bird.format_command = command;
      break;
    case 'L':
      break;  // hemisphere: the emulated transmitter field has no ambiguity to resolve
    case 'P':
      if (args[0] == 3 && !options_.extended_range) bird.full_scale_inches = args[1] == 1 ? 72.0 : 36.0;
      if (args[0] == 35) group_mode_ = args[1] != 0;
      break;
    case 'O':
      if (args[0] == 3) {
        const std::uint8_t scale = bird.full_scale_inches == 72.0 ? 1 : 0;
        write_out({scale, 0});
      } else {
        write_out({0, 0});
      }
      break;
    default:
      break;  // unknown bytes are ignored, as line noise would be
  }
  return true;
}

void BirdEmulator::send_records() {
  const int first = 1;
  const int last = group_mode_ ? options_.bird_count : 1;
  for (int address = first; address <= last; ++address) {
    Bird& bird = birds_[static_cast<std::size_t>(address - 1)];
    SentRecord record;
    record.address = address;
    record.index = bird.next_index++;
    record.pose = options_.pose_source(address, record.index);
    record.full_scale_inches = bird.full_scale_inches;
    record.format_command = bird.format_command;
    record.group_mode = group_mode_;
    record.connection = connection_;
    std::vector<std::uint8_t> bytes = encode_record(address, record.pose, bird);
    if (!garbage_.empty()) {
      write_out(garbage_);
      garbage_.clear();
    }
    if (drop_count_ > 0) {
      const std::size_t from = std::min(drop_offset_, bytes.size());
      const std::size_t to = std::min(from + drop_count_, bytes.size());
      bytes.erase(bytes.begin() + static_cast<long>(from), bytes.begin() + static_cast<long>(to));
      drop_count_ = 0;
      record.damaged = true;
    }
    write_out(bytes);
    sent_.push_back(record);
  }
}

std::vector<std::uint8_t> BirdEmulator::encode_record(int address, const EmulatedPose& pose,
                                                      const Bird& bird) const {
  std::vector<std::uint8_t> out;
  const std::uint8_t f = bird.format_command;
  if (has_position(f)) {
    for (int axis = 0; axis < 3; ++axis) put_word(out, pose.position_in[axis] / bird.full_scale_inches);
  }
  if (f == 'W' || f == 'Y') {
    for (int axis = 0; axis < 3; ++axis) put_word(out, pose.angles_deg[axis] / 180.0);
  }
  if (f == 'X' || f == 'Z') {
    // The manual's matrix is transmitter → sensor, (Rz·Ry·Rx)ᵀ, sent column by column: that is
    // the rows of Rz(azimuth)·Ry(elevation)·Rx(roll).
    const Trig t = trig(pose.angles_deg, 1.0);
    const double r[3][3] = {
        {t.ca * t.ce, t.ca * t.se * t.sr - t.sa * t.cr, t.ca * t.se * t.cr + t.sa * t.sr},
        {t.sa * t.ce, t.sa * t.se * t.sr + t.ca * t.cr, t.sa * t.se * t.cr - t.ca * t.sr},
        {-t.se, t.ce * t.sr, t.ce * t.cr},
    };
    for (const auto& row : r) {
      for (const double element : row) put_word(out, element);
    }
  }
  if (f == '\\' || f == ']') {
    // q = qz(azimuth)·qy(elevation)·qx(roll), w first.
    const Trig h = trig(pose.angles_deg, 0.5);
    double q[4] = {h.ca * h.ce * h.cr + h.sa * h.se * h.sr, h.ca * h.ce * h.sr - h.sa * h.se * h.cr,
                   h.ca * h.se * h.cr + h.sa * h.ce * h.sr, h.sa * h.ce * h.cr - h.ca * h.se * h.sr};
    if (q[0] < 0.0) {
      for (double& v : q) v = -v;
    }
    for (const double v : q) put_word(out, v);
  }
  if (!out.empty()) out[0] |= 0x80;  // phasing bit
  if (group_mode_) out.push_back(static_cast<std::uint8_t>(address));
  return out;
}

void BirdEmulator::write_out(const std::vector<std::uint8_t>& bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(master_fd_, bytes.data() + done, bytes.size() - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
    } else if (n < 0 && errno == EINTR) {
      continue;
    } else {
      return;  // nobody reading and the pty buffer is full: the bytes are lost, as on a real line
    }
  }
}

}  // namespace gazelight::tools
