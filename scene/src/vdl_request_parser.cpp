// parse_vdl_request(): one pass over the request's text, straight into the controllers' sets (after
// a scan that only counts the elements of each list, so that the sets are allocated once). A request
// may hold 10^6 lights; building even one nlohmann::json value per light (through its SAX events)
// took most of the time and memory, so lights and luminous objects in their common form are read by
// JsonCursor with no allocation.
//
// The common form is plain keys of the schema, each once, numbers in range and the known strings.
// Anything else in an element (an unknown or repeated key, a wrong type, a value out of range, an
// escape in a string, a syntax error) sends the whole element back to its start, to be parsed by
// nlohmann::json and read by vdl_request_readers.cpp, which has every check and message of the
// schema. A syntax error takes its message from platform::first_json_text_error(). So results and
// messages do not depend on which way a value was read. The camera and the other top-level values are
// small and always go the nlohmann way.
#include <algorithm>
#include <set>
#include <string>
#include <string_view>
#include <utility>

#include "gazelight/platform/json_text.hpp"
#include "gazelight/scene/vdl_request.hpp"
#include "json_cursor.hpp"
#include "json_reader.hpp"
#include "vdl_request_readers.hpp"

namespace gazelight::scene {
namespace {

using detail::JsonCursor;
using detail::JsonReader;
using detail::LoadError;
using detail::NumberRange;
using nlohmann::json;

/// A light in the common form, read but not yet added.
struct CommonLight {
  lighting::GazeLightKind kind = lighting::GazeLightKind::kPoint;
  glm::vec3 position{0.0f};
  glm::vec3 direction{0.0f, 0.0f, -1.0f};
  bool beam = false;
  float gain = lighting::kDefaultGazeGain;
  float dsc_min = lighting::kDefaultDscMin;
  float dist_min = lighting::kDefaultBeamDistMin;
  float dist_max = lighting::kDefaultBeamDistMax;
  float c0 = lighting::kDefaultBeamC0;
  float c1 = lighting::kDefaultBeamC1;
  float c2 = lighting::kDefaultBeamC2;
};

class RequestParser {
 public:
  RequestParser(std::string_view text, const std::string& source)
      : text_(text), source_(source), reader_(source), cursor_(text) {}

  VdlRequest parse() {
    json root;
    if (cursor_.peek() == '{') {
      root = top_level_object();
    } else {
      root = value_by_nlohmann();  // not an object: refused once the text is read
    }
    if (!cursor_.at_end()) fail_syntax();
    detail::read_vdl_top_level(reader_, root, request_);
    return std::move(request_);
  }

 private:
  /// The top-level object, its "lights" and "luminous" arrays read element by element and left
  /// empty.
  json top_level_object() {
    (void)cursor_.consume('{');
    json root = json::object();
    if (cursor_.consume('}')) return root;
    std::set<std::string, std::less<>> keys;
    for (;;) {
      std::string key = object_key();
      // A key given twice: the first error of the text, which first_json_text_error() describes.
      if (!keys.insert(key).second || !cursor_.consume(':')) fail_syntax();
      const bool list = key == "lights" || key == "luminous";
      if (list && cursor_.peek() == '[') {
        read_list(key == "lights");
        root[key] = json::array();
      } else {
        root[key] = value_by_nlohmann();
      }
      if (cursor_.consume(',')) continue;
      if (cursor_.consume('}')) return root;
      fail_syntax();
    }
  }

  std::string object_key() {
    std::string_view plain;
    if (cursor_.plain_string(plain)) return std::string(plain);
    if (cursor_.peek() != '"') fail_syntax();
    return value_by_nlohmann().get<std::string>();  // escapes, UTF-8
  }

  /// Room in the request for the elements of the array at the cursor, counted by skipping them:
  /// growing the sets step by step instead took half as much memory again as they end up with.
  void reserve_for_list(bool lights) {
    const size_t start = cursor_.offset();
    size_t count = 0;
    (void)cursor_.consume('[');
    if (!cursor_.consume(']')) {
      while (cursor_.skip_value()) {
        ++count;
        if (!cursor_.consume(',')) break;
      }
    }
    cursor_.seek(start);
    // A hint, bounded by a size no common light is smaller than: `[1,1,...]` reserves no gigabytes.
    count = std::min(count, text_.size() / 16);
    if (lights) {
      request_.lights.reserve(request_.lights.size() + count);
      request_.gaze_lights.reserve(request_.gaze_lights.size() + count);
      request_.beam_lamps.reserve(request_.beam_lamps.size() + count);
    } else {
      request_.luminous.reserve(request_.luminous.size() + count);
    }
  }

  void read_list(bool lights) {
    reserve_for_list(lights);
    (void)cursor_.consume('[');
    if (cursor_.consume(']')) return;
    for (size_t index = 0;; ++index) {
      (void)cursor_.skip_space();
      const size_t start = cursor_.offset();
      if (!(lights ? common_light() : common_luminous())) {
        cursor_.seek(start);
        const json element = value_by_nlohmann();
        const std::string path = detail::child_path(lights ? "/lights" : "/luminous", index);
        if (lights) {
          detail::read_vdl_light(reader_, element, path, request_);
        } else {
          detail::read_vdl_luminous(reader_, element, path, request_);
        }
      }
      if (cursor_.consume(',')) continue;
      if (cursor_.consume(']')) return;
      fail_syntax();
    }
  }

  /// The next value, parsed by nlohmann::json.
  json value_by_nlohmann() {
    (void)cursor_.skip_space();
    const size_t start = cursor_.offset();
    if (!cursor_.skip_value()) fail_syntax();
    Result<json> value = platform::parse_json_text(text_.substr(start, cursor_.offset() - start), source_);
    if (!value) fail_syntax();
    return std::move(value).value();
  }

  /// Throws the message of the first error in the text: the cursor stopped at or after it.
  [[noreturn]] void fail_syntax() const {
    std::string message = platform::first_json_text_error(text_, source_, /*with_path=*/true);
    if (message.empty()) {
      // The cursor refused text that nlohmann accepts: not expected, but say where.
      const auto [line, column] = platform::line_and_column(text_, cursor_.offset());
      message = source_ + ":" + std::to_string(line) + ":" + std::to_string(column) +
                ": malformed JSON: cannot read the request here";
    }
    throw LoadError(message);
  }

  // The common form. Each returns false, with the cursor anywhere inside the value, for any other.

  /// `count` numbers in `range`: [x, y, ...].
  bool numbers(float* values, int count, const NumberRange& range) {
    if (!cursor_.consume('[')) return false;
    for (int i = 0; i < count; ++i) {
      double v = 0.0;
      if ((i > 0 && !cursor_.consume(',')) || !cursor_.number(v) || !range.contains(v)) return false;
      values[i] = static_cast<float>(v);
    }
    return cursor_.consume(']');
  }

  bool vec3(glm::vec3& v) {
    float values[3];
    if (!numbers(values, 3, detail::kAnyCoordinate)) return false;
    v = {values[0], values[1], values[2]};
    return true;
  }

  bool number(float& value, const NumberRange& range) {
    double v = 0.0;
    if (!cursor_.number(v) || !range.contains(v)) return false;
    value = static_cast<float>(v);
    return true;
  }

  /// Members of an object with plain keys: `member(key)` reads each value and returns the key's
  /// bit (0 when it is not a known key or the value is not in the common form). `seen` collects the
  /// bits; a key given twice is not the common form.
  template <typename Member>
  bool members(unsigned& seen, Member member) {
    if (!cursor_.consume('{')) return false;
    if (cursor_.consume('}')) return true;
    for (;;) {
      std::string_view key;
      if (!cursor_.plain_string(key) || !cursor_.consume(':')) return false;
      const unsigned bit = member(key);
      if (bit == 0 || (seen & bit) != 0) return false;
      seen |= bit;
      if (cursor_.consume(',')) continue;
      return cursor_.consume('}');
    }
  }

  bool common_light() {
    CommonLight light;
    unsigned seen = 0;
    const bool read = members(seen, [&](std::string_view key) -> unsigned {
      if (key == "kind") {
        std::string_view kind;
        if (!cursor_.plain_string(kind)) return 0;
        if (kind == "point") {
          light.kind = lighting::GazeLightKind::kPoint;
        } else if (kind == "spot") {
          light.kind = lighting::GazeLightKind::kSpot;
        } else if (kind == "directional") {
          light.kind = lighting::GazeLightKind::kDirectional;
        } else {
          return 0;
        }
        return 1;
      }
      if (key == "position") return vec3(light.position) ? 2 : 0;
      if (key == "direction") {
        glm::vec3 v;
        return vec3(v) && detail::unit_direction(v, light.direction) ? 4 : 0;
      }
      if (key == "controller") return common_controller(light) ? 8 : 0;
      return 0;
    });
    if (!read) return false;
    if (light.beam) {
      request_.lights.push_back({true, request_.beam_lamps.size()});
      request_.beam_lamps.add(light.position, light.direction, light.dist_min, light.dist_max, light.c0,
                              light.c1, light.c2);
    } else {
      request_.lights.push_back({false, request_.gaze_lights.size()});
      request_.gaze_lights.add(light.kind, light.position, light.direction, light.gain, light.dsc_min);
    }
    return true;
  }

  bool common_controller(CommonLight& light) {
    constexpr unsigned kType = 1, kGain = 2, kDscMin = 4, kDistMin = 8, kDistMax = 16, kC0 = 32, kC1 = 64,
                       kC2 = 128;
    unsigned seen = 0;
    const bool read = members(seen, [&](std::string_view key) -> unsigned {
      if (key == "type") {
        std::string_view type;
        if (!cursor_.plain_string(type) || (type != "gaze" && type != "beam")) return 0;
        light.beam = type == "beam";
        return kType;
      }
      if (key == "gain") return number(light.gain, detail::kAnyCoefficient) ? kGain : 0;
      if (key == "dsc_min") return number(light.dsc_min, detail::kPositive) ? kDscMin : 0;
      if (key == "dist_min") return number(light.dist_min, detail::kBeamDistMin) ? kDistMin : 0;
      if (key == "dist_max") return number(light.dist_max, detail::kPositive) ? kDistMax : 0;
      if (key == "c0") return number(light.c0, detail::kAnyCoefficient) ? kC0 : 0;
      if (key == "c1") return number(light.c1, detail::kAnyCoefficient) ? kC1 : 0;
      if (key == "c2") return number(light.c2, detail::kAnyCoefficient) ? kC2 : 0;
      return 0;
    });
    // The keys allowed depend on the type, which may come last.
    const unsigned allowed =
        light.beam ? kType | kDistMin | kDistMax | kC0 | kC1 | kC2 : kType | kGain | kDscMin;
    return read && (seen & ~allowed) == 0 && (!light.beam || light.dist_max > light.dist_min);
  }

  bool common_luminous() {
    glm::vec3 center(0.0f);
    glm::vec3 normal(0.0f, 0.0f, 1.0f);
    float half_size[2] = {0.5f, 0.5f};
    float c1 = lighting::kDefaultLuminousC1;
    unsigned seen = 0;
    const bool read = members(seen, [&](std::string_view key) -> unsigned {
      if (key == "center") return vec3(center) ? 1 : 0;
      if (key == "normal") {
        glm::vec3 v;
        return vec3(v) && detail::unit_direction(v, normal) ? 2 : 0;
      }
      if (key == "half_size") return numbers(half_size, 2, detail::kPositive) ? 4 : 0;
      if (key == "c1") return number(c1, detail::kAnyCoefficient) ? 8 : 0;
      return 0;
    });
    if (!read) return false;
    request_.luminous.add(center, normal, half_size[0], half_size[1], c1);
    return true;
  }

  std::string_view text_;
  const std::string& source_;
  JsonReader reader_;
  JsonCursor cursor_;
  VdlRequest request_;
};

}  // namespace

Result<VdlRequest> parse_vdl_request(const std::string& text, const std::string& source) {
  try {
    return RequestParser(text, source).parse();
  } catch (const LoadError& error) {
    return Error{error.what()};
  } catch (const std::exception& error) {
    // Not expected (every check names its problem), but never let it escape.
    return Error{source + ": cannot read the request: " + error.what()};
  }
}

}  // namespace gazelight::scene
