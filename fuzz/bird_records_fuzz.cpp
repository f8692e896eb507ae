// The Flock of Birds record stream: bytes from the serial port split into records by the phasing
// bit (BirdRecordFramer), each record decoded and turned into a pose, as the tracker's reader
// thread does. The first input byte picks the record format, group mode and the range.
#include <array>
#include <span>

#include "fuzz_target.hpp"
#include "gazelight/hmd/tracking/flock_of_birds_records.hpp"

GAZELIGHT_FUZZ_TARGET(bird_records) {
  using namespace gazelight::hmd::tracking;
  if (size == 0) return 0;
  constexpr std::array kFormats{BirdRecordFormat::position,
                                BirdRecordFormat::angles,
                                BirdRecordFormat::matrix,
                                BirdRecordFormat::quaternion,
                                BirdRecordFormat::position_angles,
                                BirdRecordFormat::position_matrix,
                                BirdRecordFormat::position_quaternion};
  const BirdRecordFormat format = kFormats[data[0] % kFormats.size()];
  const bool group_mode = (data[0] & 0x08) != 0;
  constexpr std::array kFullScaleInches{36.0, 72.0, 144.0, 36.0};
  const double full_scale = kFullScaleInches[(data[0] >> 4) % kFullScaleInches.size()];
  const std::span<const uint8_t> stream(data + 1, size - 1);

  // One record handed over whole, whatever its length.
  if (auto measurement = decode_bird_record(stream, format, group_mode, full_scale)) {
    (void)bird_measurement_to_pose(*measurement);
  }
  BirdRecordFramer framer(format, group_mode);
  for (const uint8_t byte : stream) {
    const auto record = framer.push(byte);
    if (!record) continue;
    auto measurement = decode_bird_record(*record, format, group_mode, full_scale);
    if (measurement) (void)bird_measurement_to_pose(*measurement);
  }
  return 0;
}
