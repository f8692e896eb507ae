#include "gazelight/hmd/tracking/flock_of_birds_records.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include <glm/gtc/matrix_access.hpp>

namespace gazelight::hmd::tracking {
namespace {

constexpr double kMetresPerInch = 0.0254;
constexpr double kWordScale = 32768.0;
constexpr std::uint8_t kPhasingBit = 0x80;

struct FormatInfo {
  BirdRecordFormat format;
  std::uint8_t command;
  std::string_view name;
  std::size_t words;
  bool position;
  std::size_t angle_words;       // 3 for angles
  std::size_t matrix_words;      // 9 for a matrix
  std::size_t quaternion_words;  // 4 for a quaternion
};

constexpr std::array<FormatInfo, 7> kFormats{{
    {BirdRecordFormat::position, 'V', "pos", 3, true, 0, 0, 0},
    {BirdRecordFormat::angles, 'W', "angles", 3, false, 3, 0, 0},
    {BirdRecordFormat::matrix, 'X', "matrix", 9, false, 0, 9, 0},
    {BirdRecordFormat::quaternion, '\\', "quat", 4, false, 0, 0, 4},
    {BirdRecordFormat::position_angles, 'Y', "pos-angles", 6, true, 3, 0, 0},
    {BirdRecordFormat::position_matrix, 'Z', "pos-matrix", 12, true, 0, 9, 0},
    {BirdRecordFormat::position_quaternion, ']', "pos-quat", 7, true, 0, 0, 4},
}};

const FormatInfo& info(BirdRecordFormat format) {
  return kFormats[static_cast<std::size_t>(format)];
}

// The bird's axes (x forward, y right, z down) in gazelight's (x right, y up, z back).
glm::dvec3 bird_to_gazelight(const glm::dvec3& v) {
  return {v.y, -v.z, -v.x};
}

// The same change of axes as a matrix: its columns are the bird's unit axes in gazelight's frame.
glm::dmat3 bird_to_gazelight_matrix() {
  return glm::dmat3{glm::dvec3{0.0, 0.0, -1.0}, glm::dvec3{1.0, 0.0, 0.0}, glm::dvec3{0.0, -1.0, 0.0}};
}

Error record_error(const std::string& what) {
  return Error{"Flock of Birds record: " + what};
}

}  // namespace

std::size_t bird_record_bytes(BirdRecordFormat format, bool group_mode) {
  return info(format).words * 2 + (group_mode ? 1 : 0);
}

std::uint8_t bird_format_command(BirdRecordFormat format) {
  return info(format).command;
}

std::string_view bird_format_name(BirdRecordFormat format) {
  return info(format).name;
}

std::optional<BirdRecordFormat> bird_format_from_name(std::string_view name) {
  for (const FormatInfo& entry : kFormats) {
    if (entry.name == name) return entry.format;
  }
  return std::nullopt;
}

std::int16_t decode_bird_word(std::uint8_t lsb, std::uint8_t msb) {
  const auto bits =
      static_cast<std::uint16_t>((((lsb & 0x7Fu) << 1) | (static_cast<unsigned>(msb) << 8)) << 1);
  return static_cast<std::int16_t>(bits);
}

Result<BirdMeasurement> decode_bird_record(std::span<const std::uint8_t> record, BirdRecordFormat format,
                                           bool group_mode, double full_scale_inches) {
  const FormatInfo& fmt = info(format);
  const std::size_t expected = bird_record_bytes(format, group_mode);
  if (record.size() != expected) {
    return record_error(std::string(fmt.name) + " record must be " + std::to_string(expected) +
                        " bytes, got " + std::to_string(record.size()));
  }
  if ((record[0] & kPhasingBit) == 0) return record_error("first byte lacks the phasing bit (0x80)");
  for (std::size_t i = 1; i < record.size(); ++i) {
    if ((record[i] & kPhasingBit) != 0) {
      return record_error("byte " + std::to_string(i) +
                          " has the phasing bit set (a new record started early)");
    }
  }

  std::array<double, 12> words{};
  for (std::size_t i = 0; i < fmt.words; ++i) {
    words[i] = static_cast<double>(decode_bird_word(record[2 * i], record[2 * i + 1]));
  }

  BirdMeasurement m;
  m.format = format;
  m.address = group_mode ? record[expected - 1] : 0;
  std::size_t next = 0;
  if (fmt.position) {
    m.has_position = true;
    const double scale = full_scale_inches / kWordScale;
    m.position_in = glm::dvec3{words[0], words[1], words[2]} * scale;
    next = 3;
  }
  if (fmt.angle_words != 0) {
    m.has_angles = true;
    m.angles_deg = glm::dvec3{words[next], words[next + 1], words[next + 2]} * (180.0 / kWordScale);
  }
  if (fmt.matrix_words != 0) {
    m.has_matrix = true;
    for (std::size_t k = 0; k < 9; ++k) {
      m.matrix[static_cast<glm::length_t>(k / 3)][static_cast<glm::length_t>(k % 3)] =
          words[next + k] / kWordScale;
    }
  }
  if (fmt.quaternion_words != 0) {
    m.has_quaternion = true;
    m.quaternion = glm::dquat{words[next] / kWordScale, words[next + 1] / kWordScale,
                              words[next + 2] / kWordScale, words[next + 3] / kWordScale};
  }
  return m;
}

Result<PoseSample> bird_measurement_to_pose(const BirdMeasurement& m) {
  if (!m.has_position) return record_error("record has no position (use a pos-* format)");
  PoseSample pose;
  pose.position_m = bird_to_gazelight(m.position_in) * kMetresPerInch;
  if (m.has_angles) {
    pose.orientation = orientation_from_euler({m.angles_deg.x, m.angles_deg.y, m.angles_deg.z});
  } else if (m.has_quaternion) {
    const double norm = glm::length(m.quaternion);
    // 14-bit elements: a genuine unit quaternion is off by well under 1 %.
    if (!(std::abs(norm - 1.0) < 0.02)) {
      char text[96];
      std::snprintf(text, sizeof text, "quaternion is not a rotation (|q| = %.4f)", norm);
      return record_error(text);
    }
    const glm::dquat& q = m.quaternion;
    const glm::dvec3 axis = bird_to_gazelight({q.x, q.y, q.z});
    pose.orientation = glm::normalize(glm::dquat{q.w, axis.x, axis.y, axis.z});
  } else if (m.has_matrix) {
    const glm::dmat3 sensor_to_bird = glm::transpose(m.matrix);
    const glm::dmat3 error = sensor_to_bird * m.matrix - glm::dmat3{1.0};
    double worst = 0.0;
    for (int c = 0; c < 3; ++c) {
      for (int r = 0; r < 3; ++r) worst = std::max(worst, std::abs(error[c][r]));
    }
    if (!(worst < 0.02)) return record_error("matrix is not a rotation");
    const glm::dmat3 axes = bird_to_gazelight_matrix();
    const glm::dmat3 rotation = axes * sensor_to_bird * glm::transpose(axes);
    pose.orientation = glm::normalize(glm::quat_cast(rotation));
  } else {
    return record_error("record has no orientation (use pos-angles, pos-quat or pos-matrix)");
  }
  pose.sensor = m.address > 0 ? m.address - 1 : 0;
  return pose;
}

BirdRecordFramer::BirdRecordFramer(BirdRecordFormat format, bool group_mode)
    : record_bytes_(bird_record_bytes(format, group_mode)) {}

void BirdRecordFramer::reset() {
  filled_ = 0;
  in_sync_ = false;
}

void BirdRecordFramer::lose_sync() {
  if (in_sync_) ++sync_losses_;
  in_sync_ = false;
}

std::optional<std::span<const std::uint8_t>> BirdRecordFramer::push(std::uint8_t byte) {
  if ((byte & kPhasingBit) != 0) {
    if (filled_ != 0) {
      // A record start inside a record: bytes of the partial one were lost.
      discarded_bytes_ += filled_;
      lose_sync();
    }
    buffer_[0] = byte;
    filled_ = 1;
  } else if (filled_ == 0) {
    ++discarded_bytes_;
    lose_sync();
    return std::nullopt;
  } else {
    buffer_[filled_++] = byte;
  }
  if (filled_ < record_bytes_) return std::nullopt;
  filled_ = 0;
  in_sync_ = true;
  return std::span<const std::uint8_t>(buffer_.data(), record_bytes_);
}

}  // namespace gazelight::hmd::tracking
