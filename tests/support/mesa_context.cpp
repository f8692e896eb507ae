#include "mesa_context.hpp"

#include <GL/gl.h>

#include <cstring>

// libOSMesa keeps some state allocated after OSMesaDestroyContext (Mesa 22.3, Debian 12), which
// LeakSanitizer would report against every test that renders with Mesa. Only allocations made inside
// libOSMesa are suppressed; LeakSanitizer reads this hook in the sanitizer build only. It lives here,
// with the context every Mesa test uses, so each test binary gets it exactly once.
extern "C" const char* __lsan_default_suppressions() {
  return "leak:libOSMesa.so\n";
}

namespace gazelight::test {

MesaContext::MesaContext(OSMesaContext context, int width, int height)
    : context_(context), width_(width), height_(height), buffer_(static_cast<size_t>(width) * height * 4) {}

MesaContext::~MesaContext() {
  OSMesaDestroyContext(context_);
}

Result<std::unique_ptr<MesaContext>> MesaContext::create(int width, int height) {
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            24,
                            OSMESA_STENCIL_BITS,
                            0,
                            OSMESA_ACCUM_BITS,
                            0,
                            OSMESA_PROFILE,
                            OSMESA_COMPAT_PROFILE,
                            0};
  OSMesaContext context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (context == nullptr) {
    return Error{"OSMesa: cannot create a compatibility context (is libosmesa6 installed?)"};
  }
  std::unique_ptr<MesaContext> result(new MesaContext(context, width, height));
  if (!result->make_current()) {
    return Error{"OSMesa: OSMesaMakeCurrent failed"};
  }
  return result;
}

bool MesaContext::make_current() {
  return OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_) == GL_TRUE;
}

std::vector<uint8_t> MesaContext::read_rgba_top_down() {
  glFinish();
  const size_t row_bytes = static_cast<size_t>(width_) * 4;
  std::vector<uint8_t> out(buffer_.size());
  // OSMesa's default orientation has row 0 at the bottom (GL window coordinates).
  for (int y = 0; y < height_; ++y) {
    std::memcpy(out.data() + static_cast<size_t>(y) * row_bytes,
                buffer_.data() + static_cast<size_t>(height_ - 1 - y) * row_bytes, row_bytes);
  }
  return out;
}

}  // namespace gazelight::test
