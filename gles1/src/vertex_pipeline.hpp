// What glDrawArrays and glDrawElements do once their arguments are checked: fetch the enabled
// arrays (or the current values), transform by the modelview and projection, light with
// gazelight's GL lighting (lighting/batch.hpp), and rasterize the triangles with the context's
// render state; points and lines as triangles (point_line_quads.hpp).
#pragma once

#include <cstring>
#include <span>

#include <glm/vec4.hpp>

#include "context.hpp"

namespace gazelight::gles1 {

/// Draws `mode` primitives over the vertices `indices` name (already checked against the arrays);
/// `sequential`: they are first, first + 1, … (glDrawArrays).
void draw_primitives(Context& c, GLenum mode, std::span<const uint32_t> indices, bool sequential);

/// One enabled array's memory for a draw, found once (its buffer object looked up, its stride
/// worked out) so that reading a component is a multiply and a load.
struct ArrayReader {
  const uint8_t* base = nullptr;
  size_t stride = 0;
  GLenum type = GL_FLOAT;
  int size = 0;

  ArrayReader(const Context& c, const ArrayPointer& array);
  /// Component `k` of vertex `i` as a float (GL's conversion for the type; the integer types map
  /// to [0, 1] or [−1, 1] when `normalized`), `fallback` when the array has fewer components.
  float read(uint32_t i, int k, float fallback, bool normalized) const;
  /// Every component of vertex `i`, the rest from `fallback` (float arrays read at once).
  glm::vec4 read_vec4(uint32_t i, const glm::vec4& fallback, bool normalized) const {
    if (type == GL_FLOAT && size > 0) {
      glm::vec4 v = fallback;
      std::memcpy(&v[0], base + i * stride, static_cast<size_t>(size) * sizeof(float));
      return v;
    }
    glm::vec4 v = fallback;
    for (int k = 0; k < size && k < 4; ++k) v[k] = read(i, k, fallback[k], normalized);
    return v;
  }
};

/// Bytes one element of `type` takes (0 for a type GL does not take in arrays).
int type_bytes(GLenum type);

}  // namespace gazelight::gles1
