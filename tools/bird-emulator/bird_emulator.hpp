// A Flock of Birds emulator for tests: it speaks the bird's RS-232 protocol on the master side of a
// real pseudo-terminal pair (openpty), so a driver opens device_path() exactly like /dev/ttyUSB0.
//
// It understands POINT, STREAM, SLEEP, RUN, the record-format commands, HEMISPHERE, CHANGE position
// scaling / group mode / FBB auto-configuration, EXAMINE position scaling, and the FBB address
// prefix. It streams known poses (pose_source, or default_emulated_pose) and logs every record it
// sends, so a test can compare what the driver decoded with what was sent. Faults on demand:
// garbage bytes, bytes dropped from a record, a stall, an unplugged and re-plugged cable (the pty
// pair closed and a new one opened behind a stable symlink); and two personalities that are not
// birds.
//
// The encoding here is written independently of gazelight's decoder (hmd/tracking), from the
// protocol facts in docs/tracking.md, so the two check each other.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <glm/vec3.hpp>

namespace gazelight::tools {

/// A pose in the bird's own terms: x forward, y right, z down from the transmitter, inches; angles
/// azimuth, elevation, roll in degrees.
struct EmulatedPose {
  glm::dvec3 position_in{0.0};
  glm::dvec3 angles_deg{0.0};
};

/// The default path: every index gives a distinct pose, positions within ±30 inches, angles within
/// ±170° / ±80°, so any full-scale setting can carry it.
EmulatedPose default_emulated_pose(int address, std::uint64_t index);

enum class EmulatorPersonality : std::uint8_t {
  bird,     ///< a Flock of Birds
  silent,   ///< reads commands, never answers (nothing connected, or wrong baud at the far end)
  chatter,  ///< answers every command with ASCII text (a GPS or modem on the port)
};

struct BirdEmulatorOptions {
  /// Birds on the emulated bus (addresses 1 … bird_count).
  int bird_count = 1;
  /// Extended range transmitter: positions are always scaled to 144 inches.
  bool extended_range = false;
  /// Time between records (or groups of records) in STREAM mode.
  std::chrono::microseconds stream_period{2000};
  EmulatorPersonality personality = EmulatorPersonality::bird;
  /// Pose of bird `address` for its `index`-th record; default_emulated_pose when empty.
  std::function<EmulatedPose(int address, std::uint64_t index)> pose_source;
  /// When set, device_path() is this symlink to the current pty (as udev's /dev/serial/by-id links
  /// name an adapter), so it stays the same through unplug() and replug().
  std::string link_path;
};

/// One record the emulator sent.
struct SentRecord {
  int address = 1;
  std::uint64_t index = 0;
  EmulatedPose pose;
  double full_scale_inches = 36.0;
  std::uint8_t format_command = 'Y';
  bool group_mode = false;
  /// Bytes were dropped from this record (fault injection): the driver cannot decode it.
  bool damaged = false;
  /// Which pty pair it went out on: 0 at start, one more after each replug().
  int connection = 0;
};

class BirdEmulator {
 public:
  /// Opens the pty pair (raw mode) and starts the emulator thread.
  static std::unique_ptr<BirdEmulator> start(BirdEmulatorOptions options, std::string* error = nullptr);
  ~BirdEmulator();
  BirdEmulator(const BirdEmulator&) = delete;
  BirdEmulator& operator=(const BirdEmulator&) = delete;

  /// The terminal the driver opens (/dev/pts/N, or the link_path option).
  const std::string& device_path() const {
    return options_.link_path.empty() ? device_path_ : options_.link_path;
  }

  /// Pulls the cable: stops the emulator thread and closes both ends of the pty pair (the driver's
  /// end hangs up) and removes the link. The birds keep their settings, as with a cable pulled.
  void unplug();
  /// Plugs it back: a new pty pair, the link pointed at it, the thread running again. False (and
  /// `error` set) when no pty could be opened.
  bool replug(std::string* error = nullptr);

  /// Sends these bytes before the next record.
  void inject_garbage(std::vector<std::uint8_t> bytes);
  /// The next record goes out with `count` bytes from `offset` missing (offset 0 drops the
  /// phasing byte).
  void drop_bytes_from_next_record(std::size_t offset, std::size_t count);
  /// While stalled no record is sent (commands are still read).
  void set_stalled(bool stalled);

  std::vector<SentRecord> sent_records() const;
  /// Every byte received from the driver, in order.
  std::vector<std::uint8_t> received_bytes() const;
  bool streaming() const;
  bool sleeping() const;
  bool group_mode() const;
  /// Waits until at least `count` records have been sent; false on timeout.
  bool wait_for_records(std::size_t count, std::chrono::milliseconds timeout) const;
  /// Waits until a SLEEP command has arrived; false on timeout.
  bool wait_for_sleep(std::chrono::milliseconds timeout) const;

  BirdEmulator(BirdEmulatorOptions options, int master_fd, int slave_fd, std::string device_path);

 private:
  /// Opens a raw pty pair into master_fd_, slave_fd_ and device_path_ and points the link at it.
  bool open_pair(std::string* error);
  void start_thread();
  void stop_thread();
  struct Bird {
    std::uint8_t format_command = 'Y';  // POS/ANGLES after reset
    double full_scale_inches = 36.0;
    std::uint64_t next_index = 0;
  };

  void run();
  void handle_input(const std::uint8_t* bytes, std::size_t count);
  /// Parses and applies complete commands from pending_; returns false if more bytes are needed.
  bool apply_next_command();
  void send_records();
  std::vector<std::uint8_t> encode_record(int address, const EmulatedPose& pose, const Bird& bird) const;
  void write_out(const std::vector<std::uint8_t>& bytes);

  BirdEmulatorOptions options_;
  int master_fd_ = -1;
  int slave_fd_ = -1;
  std::string device_path_;

  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  std::vector<Bird> birds_;
  std::vector<std::uint8_t> pending_;  // received command bytes not yet complete
  std::vector<std::uint8_t> received_;
  std::vector<SentRecord> sent_;
  std::vector<std::uint8_t> garbage_;
  std::size_t drop_offset_ = 0;
  std::size_t drop_count_ = 0;
  int addressed_ = 0;  // FBB prefix for the next command (0: none)
  bool streaming_ = false;
  bool sleeping_ = false;
  bool group_mode_ = false;
  bool stalled_ = false;
  bool stop_ = false;
  int connection_ = 0;
  std::thread thread_;
};

}  // namespace gazelight::tools
