// The one JSON text parser of every JSON input (scenes and their scene graphs, HMD profiles,
// light-eval and vdl-eval documents, JSON-lines traces): the same syntax (comments allowed),
// the same messages and the same refusal of a key given twice in one object everywhere.
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <utility>

#include "gazelight/core/result.hpp"

namespace gazelight::platform {

/// Parses `text`, named `name` in messages (a file name or "<stdin>"). Errors, never exceptions:
///   "<name>:<line>:<column>: malformed JSON: <why>"        (syntax; a number such as 1e999 that
///                                                          does not fit a double is one too)
///   "<name>: <JSON pointer>: key given twice in the same object"
/// Any input text a message quotes is cut to at most 80 characters.
Result<nlohmann::json> parse_json_text(std::string_view text, const std::string& name);

/// The message parse_json_text() gives for the first error in `text`, found without building the
/// document, or "" when there is none: for parsers that read the text in their own way and need the
/// same messages. With `with_path` a syntax error names the JSON pointer of the value being read
/// as well: "<name>:<line>:<column>: <pointer>: malformed JSON: <why>".
std::string first_json_text_error(std::string_view text, const std::string& name, bool with_path = false);

/// read_file(path, what, max_bytes) (file_input.hpp) and parse_json_text().
Result<nlohmann::json> read_json_file(const std::string& path, std::string_view what, std::size_t max_bytes);

/// `text` as it may appear in a message: at most `max_chars` bytes, cut with "..." (never inside a
/// UTF-8 sequence).
std::string shorten_for_message(std::string_view text, std::size_t max_chars = 80);

/// JSON pointer of member `key` (escaped as RFC 6901 requires) or element `index` of `parent`.
std::string json_child_path(const std::string& parent, std::string_view key);
std::string json_child_path(const std::string& parent, std::size_t index);

/// Byte offset in `text` to 1-based line and column (column counted in bytes).
std::pair<std::size_t, std::size_t> line_and_column(std::string_view text, std::size_t byte_offset);

}  // namespace gazelight::platform
