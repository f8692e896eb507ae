// Matrix stacks: glMatrixMode, glLoadIdentity, glLoadMatrixf, glMultMatrixf, glPushMatrix,
// glPopMatrix, glFrustumf, glOrthof, glRotatef, glTranslatef, glScalef (GL ES 1.1 section 2.10.2).
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "context.hpp"

namespace gazelight::gles1 {
namespace {

size_t max_depth(GLenum mode) {
  switch (mode) {
    case GL_PROJECTION:
      return kMaxProjectionDepth;
    case GL_TEXTURE:
      return kMaxTextureDepth;
    default:
      return kMaxModelviewDepth;
  }
}

void multiply(Context& c, const glm::mat4& m) {
  c.current_stack().back() = c.current_stack().back() * m;
}

}  // namespace
}  // namespace gazelight::gles1

namespace raster = gazelight::raster;
using gazelight::gles1::Context;
using gazelight::gles1::current;
using gazelight::gles1::set_error;

// GL's entry points keep GL's names.
// NOLINTBEGIN(readability-identifier-naming)
extern "C" {

GL_API void GL_APIENTRY glMatrixMode(GLenum mode) {
  Context* c = current();
  if (c == nullptr) return;
  if (mode != GL_MODELVIEW && mode != GL_PROJECTION && mode != GL_TEXTURE)
    return set_error(*c, GL_INVALID_ENUM);
  c->matrix_mode = mode;
}

GL_API void GL_APIENTRY glLoadIdentity() {
  Context* c = current();
  if (c == nullptr) return;
  c->current_stack().back() = glm::mat4(1.0f);
}

GL_API void GL_APIENTRY glLoadMatrixf(const GLfloat* m) {
  Context* c = current();
  if (c == nullptr || m == nullptr) return;
  c->current_stack().back() = glm::make_mat4(m);  // column-major, as GL
}

GL_API void GL_APIENTRY glMultMatrixf(const GLfloat* m) {
  Context* c = current();
  if (c == nullptr || m == nullptr) return;
  gazelight::gles1::multiply(*c, glm::make_mat4(m));
}

GL_API void GL_APIENTRY glPushMatrix() {
  Context* c = current();
  if (c == nullptr) return;
  std::vector<glm::mat4>& stack = c->current_stack();
  if (stack.size() >= gazelight::gles1::max_depth(c->matrix_mode)) return set_error(*c, GL_STACK_OVERFLOW);
  stack.push_back(stack.back());
}

GL_API void GL_APIENTRY glPopMatrix() {
  Context* c = current();
  if (c == nullptr) return;
  std::vector<glm::mat4>& stack = c->current_stack();
  if (stack.size() <= 1) return set_error(*c, GL_STACK_UNDERFLOW);
  stack.pop_back();
}

GL_API void GL_APIENTRY glFrustumf(GLfloat l, GLfloat r, GLfloat b, GLfloat t, GLfloat n, GLfloat f) {
  Context* c = current();
  if (c == nullptr) return;
  if (n <= 0.0f || f <= 0.0f || l == r || b == t || n == f) return set_error(*c, GL_INVALID_VALUE);
  gazelight::gles1::multiply(*c, glm::frustum(l, r, b, t, n, f));
}

GL_API void GL_APIENTRY glOrthof(GLfloat l, GLfloat r, GLfloat b, GLfloat t, GLfloat n, GLfloat f) {
  Context* c = current();
  if (c == nullptr) return;
  if (l == r || b == t || n == f) return set_error(*c, GL_INVALID_VALUE);
  gazelight::gles1::multiply(*c, glm::ortho(l, r, b, t, n, f));
}

GL_API void GL_APIENTRY glRotatef(GLfloat angle, GLfloat x, GLfloat y, GLfloat z) {
  Context* c = current();
  if (c == nullptr) return;
  const glm::vec3 axis(x, y, z);
  if (glm::length(axis) == 0.0f) return;  // GL leaves the result undefined; nothing is the safe choice
  gazelight::gles1::multiply(*c, glm::rotate(glm::mat4(1.0f), glm::radians(angle), glm::normalize(axis)));
}

GL_API void GL_APIENTRY glTranslatef(GLfloat x, GLfloat y, GLfloat z) {
  Context* c = current();
  if (c == nullptr) return;
  gazelight::gles1::multiply(*c, glm::translate(glm::mat4(1.0f), glm::vec3(x, y, z)));
}

GL_API void GL_APIENTRY glScalef(GLfloat x, GLfloat y, GLfloat z) {
  Context* c = current();
  if (c == nullptr) return;
  gazelight::gles1::multiply(*c, glm::scale(glm::mat4(1.0f), glm::vec3(x, y, z)));
}

}  // extern "C"
// NOLINTEND(readability-identifier-naming)
