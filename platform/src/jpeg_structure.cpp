#include "jpeg_structure.hpp"

#include <cstddef>

namespace gazelight::platform::detail {

bool jpeg_huffman_tables_valid(std::span<const uint8_t> jpeg) {
  // stb_image takes any run of 0xFF fill bytes before the SOI marker's D8 as a JPEG start.
  size_t at = 0;
  while (at < jpeg.size() && jpeg[at] == 0xFF) ++at;
  if (at == 0 || at >= jpeg.size() || jpeg[at] != 0xD8) return true;  // not a JPEG: not checked here
  ++at;                                                               // after SOI
  bool defined[2][4] = {};                                            // [class: 0 DC, 1 AC][table id]
  bool progressive = false;
  while (at + 4 <= jpeg.size()) {
    if (jpeg[at] != 0xFF) {
      ++at;  // entropy-coded data or fill: look for the next marker
      continue;
    }
    const uint8_t marker = jpeg[at + 1];
    if (marker == 0xFF || marker == 0x00 || (marker >= 0xD0 && marker <= 0xD7) || marker == 0x01) {
      ++at;  // fill byte, stuffed zero, restart marker or TEM: no length follows
      continue;
    }
    if (marker == 0xD9) break;  // EOI
    const size_t length = static_cast<size_t>(jpeg[at + 2]) << 8 | jpeg[at + 3];
    // A cut Huffman table is read on as zeros by stb_image, with garbage counts: refuse it here.
    if (marker == 0xC4 && at + 2 + length > jpeg.size()) return false;
    if (length < 2 || at + 2 + length > jpeg.size()) return true;  // stb_image reports it
    if (marker == 0xC4) {
      size_t table = at + 4;
      const size_t end = at + 2 + length;
      // stb_image reads a whole table (class/id and 16 counts) while any byte of the segment is
      // left, and builds it before checking the segment's length: check what it will read.
      const auto byte = [&](size_t i) -> uint32_t { return i < jpeg.size() ? jpeg[i] : 0; };
      while (table < end) {
        const uint32_t class_and_id = byte(table);
        if ((class_and_id >> 4) > 1 || (class_and_id & 0x0F) > 3) return false;
        defined[class_and_id >> 4][class_and_id & 0x0F] = true;
        uint32_t code = 0;
        size_t symbols = 0;
        for (int bits = 1; bits <= 16; ++bits) {
          const uint32_t count = byte(table + static_cast<size_t>(bits));
          code += count;
          symbols += count;
          if (code > (1u << bits)) return false;
          code <<= 1;
        }
        if (symbols > 256) return false;
        table += 17 + symbols;
      }
    } else if (marker == 0xDA) {
      // Ns, Ns × (component, DC table << 4 | AC table), Ss, Se, Ah/Al.
      const size_t components = jpeg[at + 4];
      if (length < 6 + 2 * components) return true;  // stb_image reports it
      // A progressive scan uses the DC tables for band 0 and the AC tables above it; a baseline or
      // sequential scan decodes whole blocks with both, whatever its band says.
      const uint8_t spectral_start = jpeg[at + 5 + 2 * components];
      const uint8_t spectral_end = jpeg[at + 6 + 2 * components];
      const bool uses_dc = !progressive || spectral_start == 0;
      const bool uses_ac = !progressive || spectral_end > 0;
      for (size_t i = 0; i < components; ++i) {
        const uint8_t tables = jpeg[at + 6 + 2 * i];
        if (uses_dc && ((tables >> 4) > 3 || !defined[0][tables >> 4])) return false;
        if (uses_ac && ((tables & 0x0F) > 3 || !defined[1][tables & 0x0F])) return false;
      }
    } else if (marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC) {
      progressive = marker == 0xC2 || marker == 0xC6 || marker == 0xCA || marker == 0xCE;  // a frame (SOFn)
    }
    at += 2 + length;
  }
  return true;
}

}  // namespace gazelight::platform::detail
