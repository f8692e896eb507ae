// Flock of Birds record decoding as pure functions over bytes: word layout, sizes, scaling, frame
// conversion and phasing-bit resynchronisation.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "gazelight/hmd/tracking/flock_of_birds_records.hpp"

namespace gazelight::hmd::tracking {
namespace {

// The bytes of a 14-bit value, by the facts' formula read backwards: the decoder computes
// ((lsb & 0x7F) << 2) | (msb << 9), so lsb holds the value's low 7 bits and msb the high 7.
void push_word(std::vector<std::uint8_t>& out, int value14) {
  const unsigned bits = static_cast<unsigned>(value14) & 0x3FFFu;
  out.push_back(static_cast<std::uint8_t>(bits & 0x7F));
  out.push_back(static_cast<std::uint8_t>(bits >> 7));
}

std::vector<std::uint8_t> record(const std::vector<int>& words14, int address = 0) {
  std::vector<std::uint8_t> out;
  for (const int w : words14) push_word(out, w);
  out[0] |= 0x80;
  if (address != 0) out.push_back(static_cast<std::uint8_t>(address));
  return out;
}

TEST(FlockRecords, WordFormulaFromTheProtocol) {
  // w = ((((lsb & 0x7F) << 1) | (msb << 8)) << 1) as int16.
  EXPECT_EQ(decode_bird_word(0x7F, 0x3F), 32764);
  EXPECT_EQ(decode_bird_word(0x00, 0x40), -32768);
  EXPECT_EQ(decode_bird_word(0x81, 0x00), 4);  // the phasing bit is not data
  EXPECT_EQ(decode_bird_word(0x7F, 0x7F), -4);
  EXPECT_EQ(decode_bird_word(0x00, 0x00), 0);
}

TEST(FlockRecords, RecordSizesMatchTheManual) {
  EXPECT_EQ(bird_record_bytes(BirdRecordFormat::position, false), 6u);
  EXPECT_EQ(bird_record_bytes(BirdRecordFormat::angles, false), 6u);
  EXPECT_EQ(bird_record_bytes(BirdRecordFormat::matrix, false), 18u);
  EXPECT_EQ(bird_record_bytes(BirdRecordFormat::quaternion, false), 8u);
  EXPECT_EQ(bird_record_bytes(BirdRecordFormat::position_angles, false), 12u);
  EXPECT_EQ(bird_record_bytes(BirdRecordFormat::position_matrix, false), 24u);
  EXPECT_EQ(bird_record_bytes(BirdRecordFormat::position_quaternion, false), 14u);
  EXPECT_EQ(bird_record_bytes(BirdRecordFormat::position_quaternion, true), 15u);
  EXPECT_EQ(bird_format_command(BirdRecordFormat::position_angles), 'Y');
  EXPECT_EQ(bird_format_command(BirdRecordFormat::position_quaternion), ']');
  EXPECT_EQ(bird_format_command(BirdRecordFormat::quaternion), '\\');
}

TEST(FlockRecords, PositionScalesWithFullScale) {
  const auto bytes = record({4096, -2048, 1, 4096, -4096, 8191});
  for (const double full_scale : {36.0, 72.0, 144.0}) {
    auto m = decode_bird_record(bytes, BirdRecordFormat::position_angles, false, full_scale);
    ASSERT_TRUE(m) << m.error().message;
    // word = value14 * 4; position = word * FS / 32768.
    EXPECT_DOUBLE_EQ(m->position_in.x, 4096.0 * 4 * full_scale / 32768.0);
    EXPECT_DOUBLE_EQ(m->position_in.y, -2048.0 * 4 * full_scale / 32768.0);
    EXPECT_DOUBLE_EQ(m->position_in.z, 4.0 * full_scale / 32768.0);
    EXPECT_DOUBLE_EQ(m->angles_deg.x, 90.0);
    EXPECT_DOUBLE_EQ(m->angles_deg.y, -180.0 * 4096 * 4 / 32768.0);
    EXPECT_DOUBLE_EQ(m->angles_deg.z, 8191.0 * 4 * 180.0 / 32768.0);
  }
}

TEST(FlockRecords, EveryFormatDecodes) {
  const std::vector<int> nine{100, 200, 300, 400, 500, 600, 700, 800, 900};
  {
    auto m = decode_bird_record(record({1, 2, 3}), BirdRecordFormat::position, false, 36.0);
    ASSERT_TRUE(m);
    EXPECT_TRUE(m->has_position && !m->has_angles && !m->has_matrix && !m->has_quaternion);
  }
  {
    auto m = decode_bird_record(record({4096, 0, 0}), BirdRecordFormat::angles, false, 36.0);
    ASSERT_TRUE(m);
    EXPECT_TRUE(m->has_angles && !m->has_position);
    EXPECT_DOUBLE_EQ(m->angles_deg.x, 90.0);
  }
  {
    auto m = decode_bird_record(record(nine), BirdRecordFormat::matrix, false, 36.0);
    ASSERT_TRUE(m);
    ASSERT_TRUE(m->has_matrix);
    EXPECT_DOUBLE_EQ(m->matrix[0][0], 100.0 * 4 / 32768.0);  // M(1,1)
    EXPECT_DOUBLE_EQ(m->matrix[0][1], 200.0 * 4 / 32768.0);  // M(2,1): second word, first column
    EXPECT_DOUBLE_EQ(m->matrix[1][0], 400.0 * 4 / 32768.0);  // M(1,2)
  }
  {
    auto m = decode_bird_record(record({8191, 0, 0, 0}), BirdRecordFormat::quaternion, false, 36.0);
    ASSERT_TRUE(m);
    EXPECT_NEAR(m->quaternion.w, 1.0, 1e-3);
  }
  std::vector<int> pos_matrix{10, 20, 30};
  pos_matrix.insert(pos_matrix.end(), nine.begin(), nine.end());
  auto pm = decode_bird_record(record(pos_matrix, 2), BirdRecordFormat::position_matrix, true, 72.0);
  ASSERT_TRUE(pm) << pm.error().message;
  EXPECT_EQ(pm->address, 2);
  EXPECT_DOUBLE_EQ(pm->position_in.z, 30.0 * 4 * 72.0 / 32768.0);
  EXPECT_DOUBLE_EQ(pm->matrix[2][2], 900.0 * 4 / 32768.0);
  auto pq = decode_bird_record(record({1, 2, 3, 8191, 0, 0, 0}), BirdRecordFormat::position_quaternion, false,
                               144.0);
  ASSERT_TRUE(pq);
  EXPECT_TRUE(pq->has_position && pq->has_quaternion);
}

TEST(FlockRecords, MalformedRecordsAreRejectedWithReasons) {
  auto bytes = record({1, 2, 3, 4, 5, 6});
  auto short_record = std::vector<std::uint8_t>(bytes.begin(), bytes.end() - 1);
  auto r = decode_bird_record(short_record, BirdRecordFormat::position_angles, false, 36.0);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("12 bytes, got 11"), std::string::npos) << r.error().message;

  auto no_phase = bytes;
  no_phase[0] &= 0x7F;
  r = decode_bird_record(no_phase, BirdRecordFormat::position_angles, false, 36.0);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("phasing"), std::string::npos);

  auto early = bytes;
  early[5] |= 0x80;
  r = decode_bird_record(early, BirdRecordFormat::position_angles, false, 36.0);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("byte 5"), std::string::npos);
}

TEST(FlockRecords, PoseIsInGazelightAxesAndMetres) {
  // Bird position (x forward 10, y right 20, z down 30 inches) → gazelight (right, up, back).
  BirdMeasurement m;
  m.has_position = true;
  m.has_angles = true;
  m.position_in = {10.0, 20.0, 30.0};
  m.angles_deg = {90.0, 0.0, 0.0};  // azimuth 90: turned right
  auto pose = bird_measurement_to_pose(m);
  ASSERT_TRUE(pose);
  EXPECT_NEAR(pose->position_m.x, 20.0 * 0.0254, 1e-12);
  EXPECT_NEAR(pose->position_m.y, -30.0 * 0.0254, 1e-12);
  EXPECT_NEAR(pose->position_m.z, -10.0 * 0.0254, 1e-12);
  const glm::dvec3 forward = pose->orientation * glm::dvec3{0.0, 0.0, -1.0};
  EXPECT_NEAR(forward.x, 1.0, 1e-12);  // looking right

  m.angles_deg = {0.0, 30.0, 0.0};  // elevation 30: looking up
  pose = bird_measurement_to_pose(m);
  ASSERT_TRUE(pose);
  EXPECT_NEAR((pose->orientation * glm::dvec3{0.0, 0.0, -1.0}).y, 0.5, 1e-12);

  m.angles_deg = {0.0, 0.0, 20.0};  // roll 20: right ear down
  pose = bird_measurement_to_pose(m);
  ASSERT_TRUE(pose);
  EXPECT_LT((pose->orientation * glm::dvec3{1.0, 0.0, 0.0}).y, -0.3);
}

TEST(FlockRecords, QuaternionAndMatrixAgreeWithAngles) {
  const double a = glm::radians(40.0);
  const double e = glm::radians(-25.0);
  const double r = glm::radians(10.0);
  // q = qz(a) qy(e) qx(r) in the bird's axes (sensor → transmitter, like the angles).
  const glm::dquat q = glm::angleAxis(a, glm::dvec3{0, 0, 1}) * glm::angleAxis(e, glm::dvec3{0, 1, 0}) *
                       glm::angleAxis(r, glm::dvec3{1, 0, 0});
  BirdMeasurement angles;
  angles.has_position = angles.has_angles = true;
  angles.angles_deg = {40.0, -25.0, 10.0};
  BirdMeasurement quaternion;
  quaternion.has_position = quaternion.has_quaternion = true;
  quaternion.quaternion = q;
  BirdMeasurement matrix;
  matrix.has_position = matrix.has_matrix = true;
  matrix.matrix = glm::transpose(glm::mat3_cast(q));  // the manual's transmitter → sensor matrix
  const auto from_angles = bird_measurement_to_pose(angles);
  const auto from_quaternion = bird_measurement_to_pose(quaternion);
  const auto from_matrix = bird_measurement_to_pose(matrix);
  ASSERT_TRUE(from_angles && from_quaternion && from_matrix);
  EXPECT_LT(angle_between_deg(from_angles->orientation, from_quaternion->orientation), 1e-6);
  EXPECT_LT(angle_between_deg(from_angles->orientation, from_matrix->orientation), 1e-6);

  quaternion.quaternion = glm::dquat{0.5, 0.0, 0.0, 0.0};
  const auto bad = bird_measurement_to_pose(quaternion);
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("|q|"), std::string::npos);
}

// Feeds bytes and returns the first word of every record the framer produced.
std::vector<int> frame_all(BirdRecordFramer& framer, const std::vector<std::uint8_t>& bytes) {
  std::vector<int> firsts;
  for (const std::uint8_t b : bytes) {
    if (auto rec = framer.push(b)) firsts.push_back(decode_bird_word((*rec)[0], (*rec)[1]) / 4);
  }
  return firsts;
}

std::vector<std::uint8_t> stream_of(const std::vector<int>& first_words) {
  std::vector<std::uint8_t> out;
  for (const int w : first_words) {
    const auto r = record({w, 1, 2, 3, 4, 5});
    out.insert(out.end(), r.begin(), r.end());
  }
  return out;
}

TEST(FlockRecords, FramerSplitsCleanStream) {
  BirdRecordFramer framer(BirdRecordFormat::position_angles, false);
  EXPECT_EQ(frame_all(framer, stream_of({11, 22, 33})), (std::vector<int>{11, 22, 33}));
  EXPECT_EQ(framer.sync_losses(), 0u);
  EXPECT_EQ(framer.discarded_bytes(), 0u);
}

TEST(FlockRecords, StartupJunkIsDiscardedButNotAFault) {
  BirdRecordFramer framer(BirdRecordFormat::position_angles, false);
  auto bytes = stream_of({11, 22});
  bytes.insert(bytes.begin(), {0x01, 0x02, 0x03});
  EXPECT_EQ(frame_all(framer, bytes), (std::vector<int>{11, 22}));
  EXPECT_EQ(framer.sync_losses(), 0u);
  EXPECT_EQ(framer.discarded_bytes(), 3u);
}

TEST(FlockRecords, GarbageCostsOneFaultAndNoGoodRecord) {
  BirdRecordFramer framer(BirdRecordFormat::position_angles, false);
  auto first = stream_of({11});
  auto rest = stream_of({22, 33});
  // Garbage with false record starts (MSB set) among plain bytes.
  std::vector<std::uint8_t> bytes = first;
  bytes.insert(bytes.end(), {0x13, 0x85, 0x22, 0x7F, 0xC0, 0x01});
  bytes.insert(bytes.end(), rest.begin(), rest.end());
  EXPECT_EQ(frame_all(framer, bytes), (std::vector<int>{11, 22, 33}));
  EXPECT_EQ(framer.sync_losses(), 1u);
  EXPECT_EQ(framer.discarded_bytes(), 6u);
}

TEST(FlockRecords, LostByteResynchronisesOnTheNextRecord) {
  for (const std::size_t lost : {0u, 1u, 5u, 11u}) {
    BirdRecordFramer framer(BirdRecordFormat::position_angles, false);
    auto bytes = stream_of({11, 22, 33, 44});
    bytes.erase(bytes.begin() + 12 + static_cast<long>(lost));  // a byte of record 22
    EXPECT_EQ(frame_all(framer, bytes), (std::vector<int>{11, 33, 44})) << "lost byte " << lost;
    EXPECT_EQ(framer.sync_losses(), 1u) << "lost byte " << lost;
    EXPECT_EQ(framer.discarded_bytes(), 11u);
  }
}

TEST(FlockRecords, GroupModeRecordsCarryTheAddress) {
  BirdRecordFramer framer(BirdRecordFormat::position_angles, true);
  std::vector<std::uint8_t> bytes = record({11, 0, 0, 0, 0, 0}, 1);
  const auto second = record({22, 0, 0, 0, 0, 0}, 2);
  bytes.insert(bytes.end(), second.begin(), second.end());
  std::vector<int> addresses;
  for (const std::uint8_t b : bytes) {
    if (auto rec = framer.push(b)) {
      auto m = decode_bird_record(*rec, BirdRecordFormat::position_angles, true, 36.0);
      ASSERT_TRUE(m);
      addresses.push_back(m->address);
    }
  }
  EXPECT_EQ(addresses, (std::vector<int>{1, 2}));
}

}  // namespace
}  // namespace gazelight::hmd::tracking
