// Ascension Flock of Birds data records (RS-232), decoded as pure functions over bytes.
//
// Facts (docs/tracking.md cites them): the first byte of a record has its most significant bit set
// (the phasing bit), every later byte has it clear. Data words are two bytes, least significant
// first, 7 data bits each: w = ((((lsb & 0x7F) << 1) | (msb << 8)) << 1) as int16 (14 significant
// bits). In group mode one address byte (the bird's FBB address) follows the record.
// Scaling: position = w · FS / 32768 inches (FS 36, 72 or 144), angles = w · 180 / 32768 degrees,
// matrix and quaternion elements = w / 32768.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "gazelight/core/result.hpp"
#include "gazelight/hmd/tracking/pose.hpp"

namespace gazelight::hmd::tracking {

enum class BirdRecordFormat : std::uint8_t {
  position,             ///< 'V': x, y, z
  angles,               ///< 'W': azimuth, elevation, roll
  matrix,               ///< 'X': 9 elements
  quaternion,           ///< '\': w, x, y, z
  position_angles,      ///< 'Y'
  position_matrix,      ///< 'Z'
  position_quaternion,  ///< ']'
};

/// Longest record: POS/MATRIX (24 bytes) plus the group-mode address byte.
inline constexpr std::size_t kMaxBirdRecordBytes = 25;

/// Bytes in one record, including the address byte in group mode.
std::size_t bird_record_bytes(BirdRecordFormat format, bool group_mode);
/// The command byte that selects the format ('V', 'W', 'X', '\\', 'Y', 'Z', ']').
std::uint8_t bird_format_command(BirdRecordFormat format);
/// "pos-angles", "pos-quat", ... (the `mode=` names of the fob: source).
std::string_view bird_format_name(BirdRecordFormat format);
std::optional<BirdRecordFormat> bird_format_from_name(std::string_view name);

/// One data word from its two bytes (least significant byte first).
std::int16_t decode_bird_word(std::uint8_t lsb, std::uint8_t msb);

/// A record's values as the bird sent them: its own axes (x forward, y right, z down, from the
/// transmitter), inches and degrees.
struct BirdMeasurement {
  BirdRecordFormat format = BirdRecordFormat::position_angles;
  /// Group mode: the FBB address byte that followed the record; 0 otherwise.
  int address = 0;
  bool has_position = false;
  bool has_angles = false;
  bool has_matrix = false;
  bool has_quaternion = false;
  glm::dvec3 position_in{0.0};
  /// Azimuth (about z), elevation (about y), roll (about x), degrees.
  glm::dvec3 angles_deg{0.0};
  /// Elements in the order sent: the manual's M(1,1), M(2,1), M(3,1), M(1,2), … (column by column)
  /// land in matrix[0][0], matrix[0][1], matrix[0][2], matrix[1][0], … (GLM is column-major).
  glm::dmat3 matrix{1.0};
  /// w, x, y, z as sent (not normalised).
  glm::dquat quaternion{1.0, 0.0, 0.0, 0.0};
};

/// Decodes one complete record. Fails (naming what is wrong) when the length does not match the
/// format, the first byte lacks the phasing bit or a later byte has it.
Result<BirdMeasurement> decode_bird_record(std::span<const std::uint8_t> record, BirdRecordFormat format,
                                           bool group_mode, double full_scale_inches);

/// The measurement as a pose in gazelight's tracker frame (metres; see pose.hpp). Orientation comes
/// from angles, a quaternion (taken as the same rotation as the angles: sensor → transmitter) or a
/// matrix (taken as the manual's transmitter → sensor matrix, i.e. the transpose). Fails when the
/// record has no position or no orientation, or its quaternion/matrix is far from a rotation.
Result<PoseSample> bird_measurement_to_pose(const BirdMeasurement& measurement);

/// Splits a byte stream into records by the phasing bit. A byte with the phasing bit starts a
/// record (abandoning any partial one); bytes without it that do not continue a record are thrown
/// away. So after garbage or a lost byte the first complete record that follows is decoded again.
/// Each loss of sync counts once, however many bytes it takes to recover.
class BirdRecordFramer {
 public:
  BirdRecordFramer(BirdRecordFormat format, bool group_mode);

  /// Feeds one byte; returns the complete record (valid until the next push) when this byte ends one.
  std::optional<std::span<const std::uint8_t>> push(std::uint8_t byte);
  /// Forgets any partial record and the sync state (e.g. after flushing the port).
  void reset();

  std::size_t record_bytes() const { return record_bytes_; }
  std::uint64_t sync_losses() const { return sync_losses_; }
  std::uint64_t discarded_bytes() const { return discarded_bytes_; }

 private:
  void lose_sync();

  std::array<std::uint8_t, kMaxBirdRecordBytes> buffer_{};
  std::size_t record_bytes_;
  std::size_t filled_ = 0;
  bool in_sync_ = false;
  std::uint64_t sync_losses_ = 0;
  std::uint64_t discarded_bytes_ = 0;
};

}  // namespace gazelight::hmd::tracking
