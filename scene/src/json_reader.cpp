#include "json_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "gazelight/platform/json_text.hpp"

namespace gazelight::scene::detail {
namespace {

std::string format_number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.9g", value);
  return buffer;
}

std::string describe_range(const NumberRange& range) {
  return std::string(range.min_exclusive ? "> " : ">= ") + format_number(range.min) + " and " +
         (range.max_exclusive ? "< " : "<= ") + format_number(range.max);
}

/// Levenshtein distance, for "did you mean" suggestions.
size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<size_t> previous(b.size() + 1);
  std::vector<size_t> current(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) {
    previous[j] = j;
  }
  for (size_t i = 1; i <= a.size(); ++i) {
    current[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t substitution = previous[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      current[j] = std::min({previous[j] + 1, current[j - 1] + 1, substitution});
    }
    std::swap(previous, current);
  }
  return previous[b.size()];
}

}  // namespace

std::pair<size_t, size_t> line_and_column(std::string_view text, size_t byte_offset) {
  return platform::line_and_column(text, byte_offset);
}

json parse_json_text(const std::string& text, const std::string& file) {
  Result<json> root = platform::parse_json_text(text, file);
  if (!root) throw LoadError(root.error().message);
  return std::move(root).value();
}

std::string child_path(const std::string& parent, std::string_view key) {
  return platform::json_child_path(parent, key);
}

std::string child_path(const std::string& parent, size_t index) {
  return platform::json_child_path(parent, index);
}

std::string describe(const json& value) {
  switch (value.type()) {
    case json::value_t::null:
      return "null";
    case json::value_t::boolean:
      return value.get<bool>() ? "true" : "false";
    case json::value_t::string: {
      std::string text = value.dump();
      if (text.size() > 40) {
        text = text.substr(0, 36) + "...\"";
      }
      return text + " (a string)";
    }
    case json::value_t::object:
      return "an object";
    case json::value_t::array:
      return "an array of " + std::to_string(value.size()) + (value.size() == 1 ? " element" : " elements");
    default:
      return value.dump();
  }
}

void JsonReader::fail(const std::string& path, const std::string& what) const {
  // A path quotes keys of the input, which may be megabytes long.
  throw LoadError(file_ + ": " +
                  (path.empty() ? std::string("top level") : platform::shorten_for_message(path)) + ": " +
                  what);
}

float JsonReader::number(const json& value, const std::string& path, const NumberRange& range) const {
  if (!value.is_number()) {
    fail(path, "expected a number " + describe_range(range) + ", got " + describe(value));
  }
  const double v = value.get<double>();
  const bool above_min = range.min_exclusive ? v > range.min : v >= range.min;
  const bool below_max = range.max_exclusive ? v < range.max : v <= range.max;
  if (!above_min) {
    fail(path, std::string("expected a number ") + (range.min_exclusive ? "> " : ">= ") +
                   format_number(range.min) + ", got " + describe(value));
  }
  if (!below_max) {
    fail(path, std::string("expected a number ") + (range.max_exclusive ? "< " : "<= ") +
                   format_number(range.max) + ", got " + describe(value));
  }
  return static_cast<float>(v);
}

int JsonReader::integer(const json& value, const std::string& path, int min, int max) const {
  // 3.0 counts as an integer: JSON does not distinguish them and some tools write numbers that way.
  const bool integral =
      value.is_number_integer() ||
      (value.is_number_float() && std::nearbyint(value.get<double>()) == value.get<double>());
  if (!integral) {
    fail(path, "expected an integer >= " + std::to_string(min) + " and <= " + std::to_string(max) + ", got " +
                   describe(value));
  }
  const double v = value.get<double>();
  if (v < min) {
    fail(path, "expected an integer >= " + std::to_string(min) + ", got " + describe(value));
  }
  if (v > max) {
    fail(path, "expected an integer <= " + std::to_string(max) + ", got " + describe(value));
  }
  return static_cast<int>(v);
}

bool JsonReader::boolean(const json& value, const std::string& path) const {
  if (!value.is_boolean()) {
    fail(path, "expected true or false, got " + describe(value));
  }
  return value.get<bool>();
}

std::string JsonReader::string(const json& value, const std::string& path) const {
  if (!value.is_string()) {
    fail(path, "expected a string, got " + describe(value));
  }
  return value.get<std::string>();
}

std::vector<float> JsonReader::numbers(const json& value, const std::string& path, size_t min_count,
                                       size_t max_count, const NumberRange& range) const {
  const std::string count = min_count == max_count
                                ? std::to_string(min_count)
                                : std::to_string(min_count) + " or " + std::to_string(max_count);
  if (!value.is_array() || value.size() < min_count || value.size() > max_count) {
    fail(path, "expected an array of " + count + " numbers, got " + describe(value));
  }
  std::vector<float> result;
  for (size_t i = 0; i < value.size(); ++i) {
    result.push_back(number(value[i], child_path(path, i), range));
  }
  return result;
}

glm::vec2 JsonReader::vec2(const json& value, const std::string& path, const NumberRange& range) const {
  const std::vector<float> v = numbers(value, path, 2, 2, range);
  return {v[0], v[1]};
}

glm::vec3 JsonReader::vec3(const json& value, const std::string& path, const NumberRange& range) const {
  const std::vector<float> v = numbers(value, path, 3, 3, range);
  return {v[0], v[1], v[2]};
}

glm::ivec2 JsonReader::ivec2(const json& value, const std::string& path, int min, int max) const {
  if (!value.is_array() || value.size() != 2) {
    fail(path, "expected an array of 2 integers, got " + describe(value));
  }
  return {integer(value[0], child_path(path, 0), min, max), integer(value[1], child_path(path, 1), min, max)};
}

glm::vec4 JsonReader::color(const json& value, const std::string& path) const {
  if (!value.is_array() || value.size() < 3 || value.size() > 4) {
    fail(path, "expected a colour [r, g, b] or [r, g, b, a] with channels in [0, 1], got " + describe(value));
  }
  const std::vector<float> v = numbers(value, path, 3, 4, kUnit);
  return {v[0], v[1], v[2], v.size() == 4 ? v[3] : 1.0f};
}

ObjectReader::ObjectReader(const JsonReader& reader, const json& value, std::string path,
                           std::initializer_list<std::string_view> allowed_keys)
    : reader_(reader), value_(value), path_(std::move(path)) {
  if (!value_.is_object()) {
    reader_.fail(path_, "expected an object, got " + describe(value_));
  }
  for (const auto& [key, unused] : value_.items()) {
    if (std::find(allowed_keys.begin(), allowed_keys.end(), key) != allowed_keys.end()) {
      continue;
    }
    std::string_view closest;
    size_t closest_distance = 3;  // suggest only keys at most two edits away
    std::string known;
    for (const std::string_view allowed : allowed_keys) {
      known += (known.empty() ? "" : ", ") + std::string(allowed);
      const size_t distance = edit_distance(key, allowed);
      if (distance < closest_distance) {
        closest = allowed;
        closest_distance = distance;
      }
    }
    reader_.fail(child_path(path_, key),
                 "unknown key \"" + platform::shorten_for_message(key) + "\"" +
                     (closest.empty() ? " (known keys here: " + known + ")"
                                      : " (did you mean \"" + std::string(closest) + "\"?)"));
  }
}

const json* ObjectReader::find(std::string_view key) const {
  const auto it = value_.find(key);
  return it == value_.end() ? nullptr : &*it;
}

const json& ObjectReader::require(std::string_view key) const {
  const json* member = find(key);
  if (member == nullptr) {
    reader_.fail(path_, "missing required key \"" + std::string(key) + "\"");
  }
  return *member;
}

float ObjectReader::number_or(std::string_view key, float fallback, const NumberRange& range) const {
  const json* member = find(key);
  return member == nullptr ? fallback : reader_.number(*member, path_of(key), range);
}

int ObjectReader::integer_or(std::string_view key, int fallback, int min, int max) const {
  const json* member = find(key);
  return member == nullptr ? fallback : reader_.integer(*member, path_of(key), min, max);
}

bool ObjectReader::boolean_or(std::string_view key, bool fallback) const {
  const json* member = find(key);
  return member == nullptr ? fallback : reader_.boolean(*member, path_of(key));
}

}  // namespace gazelight::scene::detail
