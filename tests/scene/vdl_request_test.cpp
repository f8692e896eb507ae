// scene::parse_vdl_request(): a large request read in one pass gives, light for light, what the
// same lights give read one at a time and read through nlohmann::json (the way of any element not in
// the common form); errors name the source, the JSON path and what is wrong.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <string>
#include <vector>

#include "gazelight/scene/vdl_request.hpp"

namespace gazelight::scene {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

// A number in one of the forms JSON allows: integers, fractions, exponents, negative zero.
std::string number_text(int i) {
  switch (i % 7) {
    case 0:
      return std::to_string(i % 1000 - 500);
    case 1:
      return std::to_string(i % 97) + ".375";
    case 2:
      return "1.5e" + std::to_string(i % 4);
    case 3:
      return "-0";
    case 4:
      return "-2E-" + std::to_string(i % 3 + 1);
    case 5:
      return "0.1";
    default:
      return "-" + std::to_string(i % 50) + "." + std::to_string(i % 1000) + "e+1";
  }
}

std::string vec3_text(int i) {
  return "[" + number_text(i) + ", " + number_text(i + 1) + "," + number_text(i + 2) + "]";
}

// A non-zero direction.
std::string direction_text(int i) {
  return "[" + number_text(i) + ", 1.25, " + number_text(i + 3) + "]";
}

// Light `i`: every kind, every controller key, keys in different orders, defaults.
std::string light_text(int i) {
  switch (i % 6) {
    case 0:
      return R"({"kind": "point", "position": )" + vec3_text(i) + "}";
    case 1:
      return R"({"kind": "spot", "position": )" + vec3_text(i) + R"(, "direction": )" + direction_text(i) +
             R"(, "controller": {"type": "gaze", "gain": )" + number_text(i) + R"(, "dsc_min": 0.25}})";
    case 2:
      return R"({"direction": )" + direction_text(i) +
             R"(, "kind": "directional", "controller": {"dsc_min": 1e-2}})";
    case 3:
      return R"({"controller": {"c2": )" + number_text(i) +
             R"(, "dist_max": 20, "c0": 4.5, "dist_min": 0, "type": "beam"}, "position": )" + vec3_text(i) +
             "}";
    case 4:
      return "{}";
    default:
      return R"({"position": )" + vec3_text(i) +
             R"(, "direction": [0, 0, 1], "controller": {"type": "beam", "dist_min": 2, "dist_max": 3, "c0": 1, "c1": -2, "c2": 3}})";
  }
}

// The same light with its first key escaped ("\u006bind" is "kind"), which the streaming reader
// leaves to nlohmann::json.
std::string escaped(const std::string& light) {
  const size_t quote = light.find('"');
  if (quote == std::string::npos) return light;
  char escape[8];
  std::snprintf(escape, sizeof escape, "\\u%04x", static_cast<unsigned char>(light[quote + 1]));
  return light.substr(0, quote + 1) + escape + light.substr(quote + 2);
}

std::string request_text(const std::vector<std::string>& lights) {
  std::string text = R"({"camera": {"position": [0, 1.7, 0]}, "lights": [)";
  for (size_t i = 0; i < lights.size(); ++i) text += (i == 0 ? "\n" : ",\n") + lights[i];
  return text + R"(], "luminous": [{"center": [0, 1.7, -4], "half_size": [0.6, 0.4]}]})";
}

// Everything the request holds about light `i`, as bits (so that -0 and 0 differ).
std::vector<uint32_t> light_bits(const VdlRequest& request, size_t i) {
  const VdlRequest::LightRef ref = request.lights.at(i);
  std::vector<uint32_t> bits{ref.beam ? 1u : 0u};
  auto add = [&bits](float v) { bits.push_back(std::bit_cast<uint32_t>(v)); };
  const size_t k = ref.index;
  if (ref.beam) {
    const lighting::BeamLampSet& s = request.beam_lamps;
    for (const auto* v : {&s.position_x, &s.position_y, &s.position_z, &s.direction_x, &s.direction_y,
                          &s.direction_z, &s.dist_min, &s.dist_max, &s.c0, &s.c1, &s.c2}) {
      add(v->at(k));
    }
  } else {
    const lighting::GazeLightSet& s = request.gaze_lights;
    bits.push_back(static_cast<uint32_t>(s.kind.at(k)));
    for (const auto* v : {&s.position_x, &s.position_y, &s.position_z, &s.direction_x, &s.direction_y,
                          &s.direction_z, &s.gain, &s.dsc_min}) {
      add(v->at(k));
    }
  }
  return bits;
}

VdlRequest parse_ok(const std::string& text) {
  Result<VdlRequest> parsed = parse_vdl_request(text, "big.json");
  EXPECT_TRUE(parsed) << (parsed ? "" : parsed.error().message);
  return parsed ? std::move(parsed).value() : VdlRequest{};
}

std::string parse_error(const std::string& text) {
  const Result<VdlRequest> parsed = parse_vdl_request(text, "bad.json");
  return parsed ? std::string("(parsed)") : parsed.error().message;
}

TEST(VdlRequest, LargeRequestGivesWhatEachLightGivesAlone) {
  constexpr int kLights = 100000;
  std::vector<std::string> lights;
  std::vector<std::string> escaped_lights;
  for (int i = 0; i < kLights; ++i) {
    lights.push_back(light_text(i));
    escaped_lights.push_back(escaped(lights.back()));
  }
  const VdlRequest big = parse_ok(request_text(lights));
  ASSERT_EQ(big.lights.size(), static_cast<size_t>(kLights));
  EXPECT_EQ(big.beam_lamps.size(), static_cast<size_t>(2 * kLights / 6));
  EXPECT_EQ(big.gaze_lights.size() + big.beam_lamps.size(), static_cast<size_t>(kLights));
  EXPECT_EQ(big.luminous.size(), 1u);

  // Every light the same as read through nlohmann::json.
  const VdlRequest slow = parse_ok(request_text(escaped_lights));
  ASSERT_EQ(slow.lights.size(), big.lights.size());
  for (size_t i = 0; i < big.lights.size(); ++i) {
    ASSERT_EQ(light_bits(big, i), light_bits(slow, i)) << lights[i];
  }
  // A sample the same as read alone.
  for (int i = 0; i < kLights; i += 997) {
    const VdlRequest alone = parse_ok(request_text({lights[static_cast<size_t>(i)]}));
    ASSERT_EQ(alone.lights.size(), 1u);
    EXPECT_EQ(light_bits(big, static_cast<size_t>(i)), light_bits(alone, 0))
        << lights[static_cast<size_t>(i)];
  }

  // Values as written: light 6 is a point light at [-6.6e+1, -493, 8.375].
  const VdlRequest::LightRef six = big.lights[6];
  ASSERT_FALSE(six.beam);
  EXPECT_EQ(big.gaze_lights.kind[six.index], lighting::GazeLightKind::kPoint);
  EXPECT_EQ(big.gaze_lights.position_x[six.index], -66.0f);
  EXPECT_EQ(big.gaze_lights.position_y[six.index], -493.0f);
  EXPECT_EQ(big.gaze_lights.position_z[six.index], 8.375f);
  // Light 99999 (99999 % 6 == 3): a beam with c2 "-2E-1", c1 by default.
  const VdlRequest::LightRef last = big.lights[kLights - 1];
  ASSERT_TRUE(last.beam);
  EXPECT_EQ(big.beam_lamps.c2[last.index], static_cast<float>(-0.2));
  EXPECT_EQ(big.beam_lamps.c0[last.index], 4.5f);
  EXPECT_EQ(big.beam_lamps.c1[last.index], lighting::kDefaultBeamC1);
  EXPECT_EQ(big.beam_lamps.dist_min[last.index], 0.0f);
  // Light 4: all defaults.
  const VdlRequest::LightRef four = big.lights[4];
  ASSERT_FALSE(four.beam);
  EXPECT_EQ(big.gaze_lights.gain[four.index], lighting::kDefaultGazeGain);
  EXPECT_EQ(big.gaze_lights.dsc_min[four.index], lighting::kDefaultDscMin);
  EXPECT_EQ(big.gaze_lights.direction_z[four.index], -1.0f);
}

TEST(VdlRequest, CommentsByteOrderMarkAndSpaceAreJson) {
  const VdlRequest plain = parse_ok(R"({"lights": [{"kind": "spot", "position": [1, 2, 3]}]})");
  const VdlRequest decorated = parse_ok(
      "\xEF\xBB\xBF// request\n{ \"lights\" /* the list */ :\r\n\t[ { \"kind\" : \"spot\" , \"position\" : "
      "[ 1 , 2 /* y */, 3 ] // z\n } ] } // end");
  ASSERT_EQ(decorated.lights.size(), 1u);
  EXPECT_EQ(light_bits(plain, 0), light_bits(decorated, 0));
}

TEST(VdlRequest, NumbersOutsideJsonAreRefusedWithThePath) {
  const std::string prefix = R"({"lights": [{}, {}, {}, {"position": [)";
  for (const char* number : {"NaN", "nan", "inf", "-Infinity", "+1", ".5", "1.", "1e", "-"}) {
    const std::string message = parse_error(prefix + number + ", 0, 0]}]}");
    EXPECT_THAT(message, HasSubstr("bad.json:1:")) << number;
    EXPECT_THAT(message, HasSubstr(": /lights/3/position/0: malformed JSON: ")) << number;
  }
  // A leading zero or hex: the number 0, then text JSON does not expect where the next one goes.
  for (const char* number : {"01", "0x10"}) {
    EXPECT_THAT(parse_error(prefix + number + ", 0, 0]}]}"),
                HasSubstr(": /lights/3/position/1: malformed JSON: "))
        << number;
  }
  EXPECT_THAT(parse_error(prefix + "1e999, 0, 0]}]}"),
              HasSubstr("bad.json:1:39: /lights/3/position/0: the number 1e999 is out of range"));
  // Numbers that fit a double but not the range of a coordinate.
  EXPECT_THAT(parse_error(prefix + "1e300, 0, 0]}]}"),
              HasSubstr("bad.json: /lights/3/position/0: expected a number <= 1000000, got 1e+300"));
  // An integer too large for 64 bits is read as a double, as nlohmann does.
  EXPECT_THAT(
      parse_error(prefix + "12345678901234567890123, 0, 0]}]}"),
      HasSubstr("bad.json: /lights/3/position/0: expected a number <= 1000000, got 1.2345678901234568e+22"));
  // 1e-400 is 0 for nlohmann (the nearest double), and so here.
  const VdlRequest tiny = parse_ok(prefix + "1e-400, -0.0, 1000000]}]}");
  EXPECT_EQ(std::bit_cast<uint32_t>(tiny.gaze_lights.position_x[3]), 0u);
  EXPECT_EQ(std::bit_cast<uint32_t>(tiny.gaze_lights.position_y[3]), std::bit_cast<uint32_t>(-0.0f));
  EXPECT_EQ(tiny.gaze_lights.position_z[3], 1e6f);
}

TEST(VdlRequest, ErrorsNameThePlaceAndWhatIsWrong) {
  std::string many = R"({"lights": [)";
  for (int i = 0; i < 1000; ++i) many += light_text(i) + ",";
  EXPECT_EQ(
      parse_error(many + R"({"colour": [1, 1, 1]}]})"),
      R"(bad.json: /lights/1000/colour: unknown key "colour" (known keys here: kind, position, direction, controller))");
  EXPECT_EQ(parse_error(many + R"({"controller": {"gain": 1, "gain": 2}}]})"),
            "bad.json: /lights/1000/controller/gain: key given twice in the same object");
  EXPECT_EQ(
      parse_error(R"({"lights": [{"controller": {"gain": "1"}}]})"),
      R"(bad.json: /lights/0/controller/gain: expected a number >= -1000000 and <= 1000000, got "1" (a string))");
  EXPECT_EQ(
      parse_error(R"({"lights": [{"controller": {"type": "beam", "gain": 1}}]})"),
      R"(bad.json: /lights/0/controller/gain: unknown key "gain" (known keys here: type, dist_min, dist_max, c0, c1, c2))");
  EXPECT_EQ(parse_error(R"({"lights": [{"controller": {"dist_max": 5, "type": "beam", "dist_min": 5}}]})"),
            "bad.json: /lights/0/controller/dist_max: must be greater than dist_min");
  EXPECT_EQ(parse_error(R"({"luminous": [{}, {"normal": [0, 0, 0]}]})"),
            "bad.json: /luminous/1/normal: must not be the zero vector");
  EXPECT_EQ(parse_error(R"({"lights": [{}], "lights": []})"),
            "bad.json: /lights: key given twice in the same object");
  EXPECT_EQ(parse_error(R"({"lights": [7"x"]})"), "bad.json: /lights/0: expected an object, got 7");
  // A light is read when it is complete: a syntax error inside it comes first.
  EXPECT_THAT(parse_error(R"({"lights": [{"kind": "laser", "position": [1, 2, }]})"),
              HasSubstr("bad.json:1:50: /lights/0/position/2: malformed JSON: syntax error"));
  // Echoed input is cut.
  const std::string key(500, 'k');
  const std::string long_key = parse_error(R"({"lights": [{")" + key + R"(": 1}]})");
  EXPECT_THAT(long_key, HasSubstr("unknown key \"kkkk"));
  EXPECT_THAT(long_key, Not(HasSubstr(std::string(81, 'k'))));
  const std::string long_token =
      parse_error(R"({"lights": [{"kind": ")" + std::string(500, 'x') + "\x01\"}]}");
  EXPECT_THAT(long_token, HasSubstr("/lights/0/kind: malformed JSON: syntax error"));
  EXPECT_THAT(long_token, Not(HasSubstr(std::string(81, 'x'))));
}

}  // namespace
}  // namespace gazelight::scene
