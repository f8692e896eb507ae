// Checks of a JPEG's marker segments that Debian's stb_image (2.27) does not make and then
// misbehaves on: internal to the platform module, run before any stb_image call on JPEG bytes.
#pragma once

#include <cstdint>
#include <span>

namespace gazelight::platform::detail {

/// True when every Huffman table (DHT segment) is complete, holds at most 256 symbols and is a
/// valid prefix code, and every scan (SOS) uses only tables defined before it (both kinds in a
/// baseline or sequential frame; in a progressive one those its spectral band needs). stb_image accepts
/// each of these faults and then writes past its 257-entry size table, aborts on an assertion in
/// stbi__jpeg_huff_decode() or reads through an empty table (SEGV). Bytes that are not a JPEG (as
/// stb_image tells one: 0xFF fill bytes, then the SOI marker's D8) pass.
bool jpeg_huffman_tables_valid(std::span<const uint8_t> jpeg);

}  // namespace gazelight::platform::detail
