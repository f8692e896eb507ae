#include "context.hpp"

namespace gazelight::gles1 {
namespace {
thread_local Context* g_current = nullptr;
}  // namespace

Context::Context() {
  for (int i = 0; i < kMaxLights; ++i)
    lights[static_cast<size_t>(i)].light = lighting::Light::gl_default(i == 0);
  textures[0];  // the default texture object
  prepared.reserve(kMaxLights);
}

std::vector<glm::mat4>& Context::current_stack() {
  switch (matrix_mode) {
    case GL_PROJECTION:
      return projection;
    case GL_TEXTURE:
      return texture_matrix;
    default:
      return modelview;
  }
}

std::unique_ptr<Surface> create_surface(int width, int height) {
  auto surface = std::make_unique<Surface>();
  surface->color = raster::ColorBuffer(width, height, raster::PixelFormat::kRgba8888);
  surface->depth = raster::DepthBuffer(width, height);
  surface->color.clear(raster::Rgba8{0, 0, 0, 0});
  return surface;
}

std::unique_ptr<Context> create_context() {
  return std::make_unique<Context>();
}

void make_current(Context* context, Surface* draw) {
  if (context != nullptr) {
    if (draw != nullptr && !context->viewport_set) {
      // GL: the viewport and scissor start as the size of the first surface the context draws to.
      context->viewport[2] = context->scissor[2] = draw->width();
      context->viewport[3] = context->scissor[3] = draw->height();
      context->viewport_set = true;
    }
    context->draw = draw;
  }
  set_current(context);
}

Context* current() {
  return g_current;
}

void set_current(Context* context) {
  g_current = context;
}

void set_error(Context& context, GLenum code) {
  if (context.error == GL_NO_ERROR) context.error = code;
}

}  // namespace gazelight::gles1
