// An OSMesa context: Mesa's software OpenGL (llvmpipe, or softpipe with GALLIUM_DRIVER=softpipe),
// the reference renderer for gazelight's comparisons. Compatibility profile, fixed-function GL.
#pragma once

#include <GL/osmesa.h>

#include <cstdint>
#include <memory>
#include <vector>

#include "gazelight/core/result.hpp"

namespace gazelight::test {

class MesaContext {
 public:
  /// Creates an RGBA context with a 24-bit depth buffer drawing into width × height pixels.
  static Result<std::unique_ptr<MesaContext>> create(int width, int height);
  ~MesaContext();
  MesaContext(const MesaContext&) = delete;
  MesaContext& operator=(const MesaContext&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }
  /// Makes this context current (create() already does).
  bool make_current();
  /// The colour buffer as RGBA bytes with row 0 at the top (flipped from GL's bottom-up rows).
  std::vector<uint8_t> read_rgba_top_down();

 private:
  MesaContext(OSMesaContext context, int width, int height);
  OSMesaContext context_;
  int width_;
  int height_;
  std::vector<uint8_t> buffer_;
};

}  // namespace gazelight::test
