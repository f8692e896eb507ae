#include "json_cursor.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cstdint>
#include <system_error>

namespace gazelight::scene::detail {
namespace {

bool is_digit(char c) {
  return c >= '0' && c <= '9';
}

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

constexpr std::array<bool, 256> kBracketsQuotesSlash = [] {
  std::array<bool, 256> table{};
  for (const char c : std::string_view("{}[]\"/")) table[static_cast<unsigned char>(c)] = true;
  return table;
}();

/// Past the string starting at `offset` (its opening quote), escapes skipped unchecked.
bool skip_string(std::string_view text, std::size_t& offset) {
  std::size_t from = offset + 1;
  for (;;) {
    const std::size_t quote = text.find('"', from);
    if (quote == std::string_view::npos) return false;
    std::size_t backslashes = 0;
    while (quote - backslashes > offset + 1 && text[quote - backslashes - 1] == '\\') ++backslashes;
    if (backslashes % 2 == 0) {
      offset = quote + 1;
      return true;
    }
    from = quote + 1;
  }
}

/// The end of the number token at `i`, as nlohmann's lexer reads it: the longest prefix in JSON's
/// number grammar, or that and one more character when the text breaks the grammar (its error).
std::size_t number_token_end(std::string_view text, std::size_t i) {
  const std::size_t size = text.size();
  auto digits = [&] {
    if (i >= size || !is_digit(text[i])) return false;
    while (i < size && is_digit(text[i])) ++i;
    return true;
  };
  auto broken = [&] { return std::min(i + 1, size); };
  if (i < size && text[i] == '-') ++i;
  if (i < size && text[i] == '0') {
    ++i;
  } else if (!digits()) {
    return broken();
  }
  if (i < size && text[i] == '.') {
    ++i;
    if (!digits()) return broken();
  }
  if (i < size && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    if (i < size && (text[i] == '+' || text[i] == '-')) ++i;
    if (!digits()) return broken();
  }
  return i;
}

}  // namespace

JsonCursor::JsonCursor(std::string_view text) : text_(text) {
  if (text_.starts_with("\xEF\xBB\xBF")) offset_ = 3;
}

bool JsonCursor::skip_space_and_comments() {
  const std::size_t size = text_.size();
  for (;;) {
    while (offset_ < size && is_space(text_[offset_])) ++offset_;
    if (offset_ >= size || text_[offset_] != '/') return true;
    if (offset_ + 1 >= size) return false;
    if (text_[offset_ + 1] == '/') {
      // As nlohmann: to the end of the line or a NUL byte, which is skipped with the comment.
      std::size_t i = offset_ + 2;
      while (i < size && text_[i] != '\n' && text_[i] != '\r' && text_[i] != '\0') ++i;
      offset_ = i < size ? i + 1 : i;
    } else if (text_[offset_ + 1] == '*') {
      const std::size_t close = text_.find("*/", offset_ + 2);
      if (close == std::string_view::npos) return false;
      if (text_.substr(offset_ + 2, close - offset_ - 2).find('\0') != std::string_view::npos) return false;
      offset_ = close + 2;
    } else {
      return false;
    }
  }
}

bool JsonCursor::at_end() {
  // nlohmann reads a NUL byte as the end of the input.
  return skip_space() && (offset_ == text_.size() || text_[offset_] == '\0');
}

bool JsonCursor::plain_string(std::string_view& characters) {
  if (!consume('"')) return false;
  const std::size_t start = offset_;
  for (std::size_t i = start; i < text_.size(); ++i) {
    const auto c = static_cast<unsigned char>(text_[i]);
    if (c == '"') {
      characters = text_.substr(start, i - start);
      offset_ = i + 1;
      return true;
    }
    if (c == '\\' || c < 0x20 || c > 0x7E) break;
  }
  offset_ = start - 1;
  return false;
}

bool JsonCursor::number(double& value) {
  if (!skip_space()) return false;
  const std::size_t start = offset_;
  const std::size_t size = text_.size();
  std::size_t i = start;
  if (i < size && text_[i] == '-') ++i;
  if (i >= size || !is_digit(text_[i])) return false;
  if (text_[i] == '0') {
    ++i;
    if (i < size && is_digit(text_[i])) return false;  // a leading zero
  } else {
    while (i < size && is_digit(text_[i])) ++i;
  }
  bool integer = true;
  if (i < size && text_[i] == '.') {
    integer = false;
    ++i;
    if (i >= size || !is_digit(text_[i])) return false;
    while (i < size && is_digit(text_[i])) ++i;
  }
  if (i < size && (text_[i] == 'e' || text_[i] == 'E')) {
    integer = false;
    ++i;
    if (i < size && (text_[i] == '+' || text_[i] == '-')) ++i;
    if (i >= size || !is_digit(text_[i])) return false;
    while (i < size && is_digit(text_[i])) ++i;
  }
  const char* first = text_.data() + start;
  const char* last = text_.data() + i;
  // As nlohmann: an integer token that fits 64 bits is read exactly (and converted to double by
  // whoever reads it as a number), any other through the nearest double.
  if (integer) {
    if (*first == '-') {
      std::int64_t n = 0;
      const auto [end, ec] = std::from_chars(first, last, n);
      if (ec == std::errc() && end == last) {
        value = static_cast<double>(n);
        offset_ = i;
        return true;
      }
    } else {
      std::uint64_t n = 0;
      const auto [end, ec] = std::from_chars(first, last, n);
      if (ec == std::errc() && end == last) {
        value = static_cast<double>(n);
        offset_ = i;
        return true;
      }
    }
  }
  double d = 0.0;
  const auto [end, ec] = std::from_chars(first, last, d);
  if (ec != std::errc() || end != last) return false;
  value = d;
  offset_ = i;
  return true;
}

bool JsonCursor::skip_value() {
  if (!skip_space() || offset_ >= text_.size()) return false;
  const std::size_t size = text_.size();
  const char first = text_[offset_];
  if (first != '{' && first != '[') {
    if (first == '"') return skip_string(text_, offset_);
    // A number or a literal: as much as nlohmann's lexer takes for one token, so that "7x" is the
    // value 7 followed by an error, as it is for nlohmann (a bad token is left for it to refuse).
    for (const std::string_view literal : {"true", "false", "null"}) {
      if (text_.substr(offset_).starts_with(literal)) {
        offset_ += literal.size();
        return true;
      }
    }
    if (first != '-' && !is_digit(first)) return false;
    offset_ = number_token_end(text_, offset_);
    return true;
  }
  std::size_t depth = 0;
  while (offset_ < size) {
    const char c = text_[offset_];
    if (c == '{' || c == '[') {
      ++depth;
      ++offset_;
    } else if (c == '}' || c == ']') {
      ++offset_;
      if (--depth == 0) return true;
    } else if (c == '"') {
      if (!skip_string(text_, offset_)) return false;
    } else if (c == '/') {
      if (!skip_space()) return false;
    } else {
      ++offset_;
      while (offset_ < size && !kBracketsQuotesSlash[static_cast<unsigned char>(text_[offset_])]) ++offset_;
    }
  }
  return false;
}

}  // namespace gazelight::scene::detail
