#include "gazelight/platform/json_text.hpp"

#include <algorithm>
#include <vector>

#include "gazelight/platform/file_input.hpp"

namespace gazelight::platform {
namespace {

using nlohmann::json;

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
    error_position_ = position;
    last_token_ = last_token;
    error_id_ = ex.id;
    error_text_ = ex.what();
    return false;
  }

  json take() { return std::move(root_); }
  const std::string& duplicate_path() const { return duplicate_path_; }

  /// The message of a parse_error() event, for input `name`.
  std::string error_message(const std::string& name) const {
    if (error_id_ == 406) {
      // A number that does not fit a double (1e999): the place is the start of the number.
      const std::size_t start =
          error_position_ >= last_token_.size() ? error_position_ - last_token_.size() : 0;
      const auto [line, column] = line_and_column(text_, start);
      return name + ":" + std::to_string(line) + ":" + std::to_string(column) + ": the number " +
             shorten_for_message(last_token_) + " is out of range (larger than a double holds)";
    }
    // error_position_ counts the characters read: the last one read is where the parser gave up.
    const auto [line, column] = line_and_column(text_, error_position_ == 0 ? 0 : error_position_ - 1);
    std::string reason = error_text_;
    // nlohmann's text is "[json.exception.parse_error.101] parse error at line 1, column 5: why";
    // keep only "why", since the place is already in front.
    const std::size_t column_at = reason.find("column ");
    const std::size_t colon = reason.find(": ", column_at == std::string::npos ? 0 : column_at);
    if (colon != std::string::npos) reason = reason.substr(colon + 2);
    // "...; last read: '<input>'": the input may be megabytes long.
    constexpr std::string_view kLastRead = "; last read: '";
    if (const std::size_t at = reason.find(kLastRead); at != std::string::npos) {
      std::string_view token(reason);
      token = token.substr(at + kLastRead.size());
      if (!token.empty() && token.back() == '\'') token.remove_suffix(1);
      reason = reason.substr(0, at) + std::string(kLastRead) + shorten_for_message(token) + "'";
    }
    return name + ":" + std::to_string(line) + ":" + std::to_string(column) + ": malformed JSON: " + reason;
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
  std::size_t error_position_ = 0;
  std::string last_token_;
  int error_id_ = 0;
  std::string error_text_;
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
    return Error{name + ": " + shorten_for_message(builder.duplicate_path()) +
                 ": key given twice in the same object"};
  }
  if (!parsed) return Error{builder.error_message(name)};
  return builder.take();
}

Result<nlohmann::json> read_json_file(const std::string& path, std::string_view what, std::size_t max_bytes) {
  Result<std::string> text = read_file(path, what, max_bytes);
  if (!text) return text.error();
  return parse_json_text(*text, path);
}

}  // namespace gazelight::platform
