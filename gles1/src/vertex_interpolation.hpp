// The vertex at parameter t from a to b in clip coordinates, every attribute with it (exact for
// anything linear in clip space; t outside [0, 1] extends the segment). Shared by the user clip
// planes and the line quads.
#pragma once

#include "gazelight/raster/vertex.hpp"

namespace gazelight::gles1 {

inline raster::ClipVertex interpolated_vertex(const raster::ClipVertex& a, const raster::ClipVertex& b,
                                              float t) {
  raster::ClipVertex v;
  v.clip = a.clip + (b.clip - a.clip) * t;
  v.color = a.color + (b.color - a.color) * t;
  v.secondary = a.secondary + (b.secondary - a.secondary) * t;
  v.uv = a.uv + (b.uv - a.uv) * t;
  v.back_color = a.back_color + (b.back_color - a.back_color) * t;
  v.back_secondary = a.back_secondary + (b.back_secondary - a.back_secondary) * t;
  v.fog = a.fog + (b.fog - a.fog) * t;
  return v;
}

}  // namespace gazelight::gles1
