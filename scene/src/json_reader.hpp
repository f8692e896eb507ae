// Reading JSON values with precise error messages: every failure names the file, the JSON pointer
// of the offending value and what was expected. Internal to the scene module.
//
// Failures throw LoadError, which never leaves the module: load_scene() converts it to an Error.
#pragma once

#include <initializer_list>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "gazelight/core/result.hpp"

namespace gazelight::scene::detail {

using nlohmann::json;

/// A fully formatted load error message.
class LoadError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The module's boundary: runs `parse` (which throws LoadError with its full message) and returns
/// what it returns, or the error — a LoadError's message as it is, anything unexpected (never
/// meant to happen, but never let out) as "<source>: cannot <action>: <what>".
template <class Parse>
auto catch_load_errors(const std::string& source, const char* action, Parse&& parse)
    -> Result<decltype(parse())> {
  try {
    return parse();
  } catch (const LoadError& e) {
    return Error{e.what()};
  } catch (const std::exception& e) {
    return Error{source + ": cannot " + action + ": " + e.what()};
  }
}

/// Parses JSON text (comments allowed). Malformed text fails with "<file>:<line>:<column>: malformed
/// JSON: <reason>"; a key repeated within one object fails with its JSON pointer.
json parse_json_text(const std::string& text, const std::string& file);

/// JSON pointer of member `key` (escaped as RFC 6901 requires) or element `index` of `parent`.
std::string child_path(const std::string& parent, std::string_view key);
std::string child_path(const std::string& parent, size_t index);

/// A short description of a value for messages: 3, "abc" (a string), an object, an array of 2 ...
std::string describe(const json& value);

/// Byte offset in `text` to 1-based line and column (column counted in bytes).
std::pair<size_t, size_t> line_and_column(std::string_view text, size_t byte_offset);

/// Closed or open bounds for a number.
struct NumberRange {
  double min = -1e6;
  double max = 1e6;
  bool min_exclusive = false;
  bool max_exclusive = false;

  constexpr bool contains(double v) const {
    return (min_exclusive ? v > min : v >= min) && (max_exclusive ? v < max : v <= max);
  }
};

/// Bounds every coordinate, size and angle in a scene file must respect unless stated otherwise.
inline constexpr NumberRange kAnyCoordinate{};
inline constexpr NumberRange kPositive{0.0, 1e6, true, false};
inline constexpr NumberRange kUnit{0.0, 1.0, false, false};

class JsonReader {
 public:
  explicit JsonReader(std::string file) : file_(std::move(file)) {}

  const std::string& file() const { return file_; }

  /// Throws LoadError "<file>: <path>: <what>" (path "" is shown as "top level").
  [[noreturn]] void fail(const std::string& path, const std::string& what) const;

  float number(const json& value, const std::string& path, const NumberRange& range) const;
  int integer(const json& value, const std::string& path, int min, int max) const;
  bool boolean(const json& value, const std::string& path) const;
  std::string string(const json& value, const std::string& path) const;
  glm::vec2 vec2(const json& value, const std::string& path, const NumberRange& range) const;
  glm::vec3 vec3(const json& value, const std::string& path, const NumberRange& range) const;
  glm::ivec2 ivec2(const json& value, const std::string& path, int min, int max) const;
  /// RGB or RGBA, each channel in [0, 1]; alpha defaults to 1.
  glm::vec4 color(const json& value, const std::string& path) const;

  /// One of the named choices, e.g. "back" → CullMode::kBack.
  template <typename Enum>
  Enum choice(const json& value, const std::string& path,
              std::initializer_list<std::pair<std::string_view, Enum>> choices) const {
    std::string names;
    for (const auto& [name, unused] : choices) {
      names += (names.empty() ? "\"" : ", \"") + std::string(name) + "\"";
    }
    if (value.is_string()) {
      const auto& text = value.get_ref<const std::string&>();
      for (const auto& [name, result] : choices) {
        if (text == name) {
          return result;
        }
      }
    }
    fail(path, "expected one of " + names + ", got " + describe(value));
  }

 private:
  std::vector<float> numbers(const json& value, const std::string& path, size_t min_count, size_t max_count,
                             const NumberRange& range) const;

  std::string file_;
};

/// A JSON object whose keys are checked against the keys the format allows, before anything is
/// read, so a misspelt key is reported as such rather than as a missing one.
class ObjectReader {
 public:
  ObjectReader(const JsonReader& reader, const json& value, std::string path,
               std::initializer_list<std::string_view> allowed_keys);

  const std::string& path() const { return path_; }
  std::string path_of(std::string_view key) const { return child_path(path_, key); }
  bool has(std::string_view key) const { return value_.contains(key); }
  /// The member, or nullptr when absent.
  const json* find(std::string_view key) const;
  /// The member; fails "missing required key" when absent.
  const json& require(std::string_view key) const;

  float number_or(std::string_view key, float fallback, const NumberRange& range) const;
  int integer_or(std::string_view key, int fallback, int min, int max) const;
  bool boolean_or(std::string_view key, bool fallback) const;

 private:
  const JsonReader& reader_;
  const json& value_;
  std::string path_;
};

}  // namespace gazelight::scene::detail
