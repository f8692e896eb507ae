#include "gazelight/platform/json_text.hpp"

#include <algorithm>
#include <functional>
#include <set>
#include <vector>

#include "gazelight/platform/file_input.hpp"

namespace gazelight::platform {
namespace {

using nlohmann::json;

/// What nlohmann's parse_error() event tells.
struct SyntaxError {
  std::size_t position = 0;  // characters read, the last one where the parser gave up
  std::string last_token;
  int id = 0;
  std::string what;
};

/// "<name>:<line>:<column>: [<path>: ]malformed JSON: <why>", or for a number that does not fit a
/// double (1e999) "<name>:<line>:<column>: [<path>: ]the number 1e999 is out of range (...)". Any
/// input text quoted is cut to 80 characters.
std::string syntax_error_message(std::string_view text, const std::string& name, const SyntaxError& error,
                                 const std::string& path) {
  const std::string at = path.empty() ? std::string() : shorten_for_message(path) + ": ";
  if (error.id == 406) {
    // A number that does not fit a double (1e999): the place is the start of the number.
    const std::size_t start =
        error.position >= error.last_token.size() ? error.position - error.last_token.size() : 0;
    const auto [line, column] = line_and_column(text, start);
    return name + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + at + "the number " +
           shorten_for_message(error.last_token) + " is out of range (larger than a double holds)";
  }
  // The position counts the characters read: the last one read is where the parser gave up.
  const auto [line, column] = line_and_column(text, error.position == 0 ? 0 : error.position - 1);
  std::string reason = error.what;
  // nlohmann's text is "[json.exception.parse_error.101] parse error at line 1, column 5: why";
  // keep only "why", since the place is already in front.
  const std::size_t column_at = reason.find("column ");
  const std::size_t colon = reason.find(": ", column_at == std::string::npos ? 0 : column_at);
  if (colon != std::string::npos) reason = reason.substr(colon + 2);
  const std::size_t bracket = reason.find("] ");
  if (reason.starts_with("[json.exception") && bracket != std::string::npos)
    reason = reason.substr(bracket + 2);
  // "...; last read: '<input>'": the input may be megabytes long.
  constexpr std::string_view kLastRead = "; last read: '";
  // The token ends at its closing quote, which "; expected <what>" may follow.
  if (const std::size_t last_read = reason.find(kLastRead); last_read != std::string::npos) {
    const std::size_t start = last_read + kLastRead.size();
    std::size_t end = reason.rfind("'; expected ");
    if (end == std::string::npos || end < start) end = reason.size() - (reason.ends_with('\'') ? 1 : 0);
    const std::string rest = end < reason.size() ? reason.substr(end + 1) : std::string();
    reason = reason.substr(0, start) +
             shorten_for_message(std::string_view(reason).substr(start, end - start)) + "'" + rest;
  }
  return name + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + at +
         "malformed JSON: " + reason;
}

std::string duplicate_key_message(const std::string& name, const std::string& path) {
  return name + ": " + shorten_for_message(path) + ": key given twice in the same object";
}

/// Builds the document from nlohmann's SAX events, like its own DOM parser, but stops at a key
/// given twice in one object (nlohmann would keep the last value silently) and keeps the place of
/// every error instead of throwing.
class DomBuilder {
 public:
  explicit DomBuilder(std::string_view text) : text_(text) {}

  bool null() { return add(json(nullptr)); }
  bool boolean(bool value) { return add(json(value)); }
  bool number_integer(json::number_integer_t value) { return add(json(value)); }
  bool number_unsigned(json::number_unsigned_t value) { return add(json(value)); }
  bool number_float(json::number_float_t value, const json::string_t& /*text*/) { return add(json(value)); }
  bool string(json::string_t& value) { return add(json(std::move(value))); }
  bool binary(json::binary_t& value) { return add(json(std::move(value))); }

  bool start_object(std::size_t /*elements*/) { return open(json::value_t::object); }
  bool start_array(std::size_t /*elements*/) { return open(json::value_t::array); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }

  bool key(json::string_t& name) {
    Frame& frame = frames_.back();
    frame.key = name;
    if (frame.value->contains(name)) {
      duplicate_path_ = current_path();
      return false;
    }
    frame.member = &(*frame.value)[name];
    return true;
  }

  bool parse_error(std::size_t position, const std::string& last_token, const json::exception& ex) {
    error_ = SyntaxError{position, last_token, ex.id, ex.what()};
    return false;
  }

  json take() { return std::move(root_); }
  const std::string& duplicate_path() const { return duplicate_path_; }

  /// The message of a parse_error() event, for input `name`.
  std::string error_message(const std::string& name) const {
    return syntax_error_message(text_, name, error_, {});
  }

 private:
  struct Frame {
    json* value = nullptr;
    json* member = nullptr;  // objects: the member the next value goes to
    std::string key;
  };

  /// Where the next value goes: the root, the end of the innermost array, or the member of its key.
  json* place() {
    if (frames_.empty()) return &root_;
    Frame& frame = frames_.back();
    if (frame.value->is_array()) {
      frame.value->push_back(json());
      return &frame.value->back();
    }
    return frame.member;
  }

  bool add(json&& value) {
    *place() = std::move(value);
    return true;
  }

  bool open(json::value_t type) {
    json* slot = place();
    *slot = json(type);
    frames_.push_back(Frame{slot, nullptr, {}});
    return true;
  }

  bool close() {
    frames_.pop_back();
    return true;
  }

  std::string current_path() const {
    std::string path;
    for (const Frame& frame : frames_) {
      path = frame.value->is_array() ? json_child_path(path, frame.value->size() - 1)
                                     : json_child_path(path, frame.key);
    }
    return path;
  }

  std::string_view text_;
  json root_;
  std::vector<Frame> frames_;
  std::string duplicate_path_;
  SyntaxError error_;
};

/// Follows nlohmann's SAX events without keeping any value: where the parser is (for the path of an
/// error) and the keys of every open object (for a key given twice).
class ErrorFinder {
 public:
  explicit ErrorFinder(std::string_view text) : text_(text) {}

  bool null() { return value_done(); }
  bool boolean(bool /*value*/) { return value_done(); }
  bool number_integer(json::number_integer_t /*value*/) { return value_done(); }
  bool number_unsigned(json::number_unsigned_t /*value*/) { return value_done(); }
  bool number_float(json::number_float_t /*value*/, const json::string_t& /*text*/) { return value_done(); }
  bool string(json::string_t& /*value*/) { return value_done(); }
  bool binary(json::binary_t& /*value*/) { return value_done(); }

  bool start_object(std::size_t /*elements*/) { return open(false); }
  bool start_array(std::size_t /*elements*/) { return open(true); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }

  bool key(json::string_t& name) {
    Frame& frame = frames_.back();
    if (!frame.keys.insert(name).second) {
      message_ = duplicate_key_message(name_, json_child_path(path(), name));
      return false;
    }
    frame.key = name;
    frame.has_key = true;
    return true;
  }

  bool parse_error(std::size_t position, const std::string& last_token, const json::exception& ex) {
    message_ = syntax_error_message(text_, name_, SyntaxError{position, last_token, ex.id, ex.what()},
                                    with_path_ ? path() : std::string());
    return false;
  }

  std::string find(const std::string& name, bool with_path) {
    name_ = name;
    with_path_ = with_path;
    try {
      (void)json::sax_parse(text_, this, json::input_format_t::json, /*strict=*/true,
                            /*ignore_comments=*/true);
    } catch (const std::exception& e) {
      // Not expected (errors arrive as parse_error events), but never let one escape.
      return name + ": malformed JSON: " + shorten_for_message(e.what(), 160);
    }
    return message_;
  }

 private:
  struct Frame {
    bool array = false;
    std::size_t elements = 0;  // arrays: the elements read so far
    bool has_key = false;      // objects: a key was read and its value is being read
    std::string key;
    std::set<std::string, std::less<>> keys;
  };

  bool open(bool array) {
    frames_.push_back(Frame{array, 0, false, {}, {}});
    return true;
  }

  bool close() {
    frames_.pop_back();
    return value_done();
  }

  bool value_done() {
    if (frames_.empty()) return true;
    Frame& frame = frames_.back();
    if (frame.array) {
      ++frame.elements;
    } else {
      frame.has_key = false;
    }
    return true;
  }

  /// The JSON pointer of the value being read, or of the innermost object between its members.
  std::string path() const {
    std::string result;
    for (const Frame& frame : frames_) {
      if (frame.array) {
        result = json_child_path(result, frame.elements);
      } else if (frame.has_key) {
        result = json_child_path(result, frame.key);
      }
    }
    return result;
  }

  std::string_view text_;
  std::string name_;
  bool with_path_ = false;
  std::vector<Frame> frames_;
  std::string message_;
};

}  // namespace

std::string shorten_for_message(std::string_view text, std::size_t max_chars) {
  if (text.size() <= max_chars) return std::string(text);
  constexpr std::string_view kEllipsis = "...";
  std::size_t keep = max_chars > kEllipsis.size() ? max_chars - kEllipsis.size() : 0;
  // Do not cut a UTF-8 sequence: back up over continuation bytes.
  while (keep > 0 && (static_cast<unsigned char>(text[keep]) & 0xC0) == 0x80) --keep;
  return std::string(text.substr(0, keep)) + std::string(kEllipsis);
}

std::string json_child_path(const std::string& parent, std::string_view key) {
  std::string path = parent + "/";
  for (const char c : key) {
    if (c == '~') {
      path += "~0";
    } else if (c == '/') {
      path += "~1";
    } else {
      path += c;
    }
  }
  return path;
}

std::string json_child_path(const std::string& parent, std::size_t index) {
  return parent + "/" + std::to_string(index);
}

std::pair<std::size_t, std::size_t> line_and_column(std::string_view text, std::size_t byte_offset) {
  const std::size_t end = std::min(byte_offset, text.size());
  std::size_t line = 1;
  std::size_t line_start = 0;
  for (std::size_t i = 0; i < end; ++i) {
    if (text[i] == '\n') {
      ++line;
      line_start = i + 1;
    }
  }
  return {line, end - line_start + 1};
}

Result<nlohmann::json> parse_json_text(std::string_view text, const std::string& name) {
  DomBuilder builder(text);
  bool parsed = false;
  try {
    parsed = json::sax_parse(text, &builder, json::input_format_t::json, /*strict=*/true,
                             /*ignore_comments=*/true);
  } catch (const std::exception& e) {
    // Not expected (errors arrive as parse_error events), but never let one escape.
    return Error{name + ": malformed JSON: " + shorten_for_message(e.what(), 160)};
  }
  if (!builder.duplicate_path().empty()) {
    return Error{duplicate_key_message(name, builder.duplicate_path())};
  }
  if (!parsed) return Error{builder.error_message(name)};
  return builder.take();
}

std::string first_json_text_error(std::string_view text, const std::string& name, bool with_path) {
  return ErrorFinder(text).find(name, with_path);
}

Result<nlohmann::json> read_json_file(const std::string& path, std::string_view what, std::size_t max_bytes) {
  Result<std::string> text = read_file(path, what, max_bytes);
  if (!text) return text.error();
  return parse_json_text(*text, path);
}

}  // namespace gazelight::platform
