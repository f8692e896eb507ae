// A pull tokenizer over JSON text held in memory, for parsers that read a known schema straight
// into their own structures instead of building a DOM (the vdl-eval request, with 10^6 lights).
//
// It accepts only a subset of what nlohmann::json accepts with comments on (the syntax of every
// JSON input here): every read returns false, and leaves the cursor where it was, when the text is
// not in the simple form it reads. The caller then reads that value another way (nlohmann::json on
// its span) or, on a syntax error, asks platform::first_json_text_error() for the message, so the
// messages stay nlohmann's.
#pragma once

#include <cstddef>
#include <string_view>

namespace gazelight::scene::detail {

class JsonCursor {
 public:
  /// Starts at the beginning of `text`, after a UTF-8 byte order mark (nlohmann skips one too).
  explicit JsonCursor(std::string_view text);

  std::string_view text() const { return text_; }
  std::size_t offset() const { return offset_; }
  void seek(std::size_t offset) { offset_ = offset; }

  /// Skips whitespace and comments ("// ..." to the end of the line, "/* ... */"); false on a
  /// malformed comment.
  bool skip_space() {
    // Inline for the common case of no space at all (the hot path, called before every token).
    if (offset_ < text_.size()) {
      const char c = text_[offset_];
      if (c != ' ' && c != '\t' && c != '\n' && c != '\r' && c != '/') return true;
    }
    return skip_space_and_comments();
  }
  /// Whitespace and comments, then the end of the text.
  bool at_end();
  /// Whitespace and comments, then `c`: consumed and true, or false with only the space skipped.
  bool consume(char c) {
    if (!skip_space() || offset_ >= text_.size() || text_[offset_] != c) return false;
    ++offset_;
    return true;
  }
  /// Whitespace and comments, then the next character without consuming it ('\0' at the end).
  char peek() { return skip_space() && offset_ < text_.size() ? text_[offset_] : '\0'; }

  /// A string of printable ASCII without escapes: its characters, without the quotes. False for
  /// any other string (escapes, UTF-8, control characters) and anything that is not a string.
  bool plain_string(std::string_view& characters);

  /// A number in JSON's grammar (no '+', no leading zeros, no hex, inf or nan) as nlohmann reads
  /// it: an integer token exactly as a 64-bit integer then converted to double, any other as the
  /// nearest double. False when the text is not such a number or does not fit a double (1e999,
  /// and 1e-400, which nlohmann reads as 0, to keep this simple).
  bool number(double& value);

  /// Skips one value of any kind without checking it beyond matching brackets, strings and
  /// comments, for a caller that then parses the span it covered. False at the end of the text
  /// inside the value, or when the next character cannot start a value.
  bool skip_value();

 private:
  bool skip_space_and_comments();

  std::string_view text_;
  std::size_t offset_ = 0;
};

}  // namespace gazelight::scene::detail
