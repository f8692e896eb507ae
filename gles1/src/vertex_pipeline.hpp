// What glDrawArrays and glDrawElements do once their arguments are checked: fetch the enabled
// arrays (or the current values), transform by the modelview and projection, light with
// gazelight's GL lighting (lighting/batch.hpp), and rasterize the triangles with the context's
// render state. Points and lines are not drawn.
#pragma once

#include <span>

#include "context.hpp"

namespace gazelight::gles1 {

/// Draws `mode` primitives over the vertices `indices` name (already checked against the arrays).
void draw_primitives(Context& c, GLenum mode, std::span<const uint32_t> indices);

/// Reads component `k` of vertex `i` of `array` as a float (GL's conversion for its type; normalised
/// types map to [0, 1] or [−1, 1] when `normalized`), `fallback` when the array has fewer.
float array_component(const Context& c, const ArrayPointer& array, uint32_t i, int k, float fallback,
                      bool normalized);

/// Bytes one element of `type` takes (0 for a type GL does not take in arrays).
int type_bytes(GLenum type);

}  // namespace gazelight::gles1
