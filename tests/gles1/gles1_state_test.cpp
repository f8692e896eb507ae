// libGLESv1_CM's state and GL's error rules: calls without a current context do nothing, the first
// error is kept until glGetError() reads it, matrix stacks overflow and underflow, wrong enums and
// values are refused, queries answer what programs ask, the fixed-point entry points agree with
// the float ones.
#include <array>
#include <cmath>

#include "gles1_test_support.hpp"

namespace gazelight::gles1::test {
namespace {

TEST(Gles1State, WithoutACurrentContextCallsDoNothing) {
  eglMakeCurrent(eglGetDisplay(EGL_DEFAULT_DISPLAY), EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  glMatrixMode(0x1234);
  glClear(GL_COLOR_BUFFER_BIT);
  GLint value = 7;
  glGetIntegerv(GL_MAX_LIGHTS, &value);
  EXPECT_EQ(value, 7);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  EXPECT_EQ(glGetString(GL_VERSION), nullptr);
}

TEST(Gles1State, TheFirstErrorIsKeptUntilRead) {
  PbufferContext gl(16, 16);
  ASSERT_TRUE(gl.ready());
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  glMatrixMode(0x1234);
  glDrawArrays(GL_TRIANGLES, 0, -1);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  glDrawArrays(GL_TRIANGLES, 0, -1);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
}

TEST(Gles1State, MatrixStacksOverflowAndUnderflow) {
  PbufferContext gl(16, 16);
  ASSERT_TRUE(gl.ready());
  glMatrixMode(GL_MODELVIEW);
  glPopMatrix();
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_STACK_UNDERFLOW));
  GLint depth = 0;
  glGetIntegerv(GL_MAX_MODELVIEW_STACK_DEPTH, &depth);
  ASSERT_GE(depth, 16);  // GL ES 1.1's minimum
  for (GLint i = 1; i < depth; ++i) glPushMatrix();
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  glPushMatrix();
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_STACK_OVERFLOW));
  glMatrixMode(GL_PROJECTION);
  glPushMatrix();
  glPushMatrix();
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_STACK_OVERFLOW)) << "the projection stack holds 2";
  // Push keeps a copy: a translation after it is undone by the pop.
  glMatrixMode(GL_MODELVIEW);
  for (GLint i = 1; i < depth; ++i) glPopMatrix();
  glLoadIdentity();
  glPushMatrix();
  glTranslatef(1.0f, 2.0f, 3.0f);
  std::array<GLfloat, 16> m{};
  glGetFloatv(GL_MODELVIEW_MATRIX, m.data());
  EXPECT_FLOAT_EQ(m[12], 1.0f);
  EXPECT_FLOAT_EQ(m[14], 3.0f);
  glPopMatrix();
  glGetFloatv(GL_MODELVIEW_MATRIX, m.data());
  EXPECT_FLOAT_EQ(m[12], 0.0f);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST(Gles1State, WrongEnumsAndValuesAreRefused) {
  PbufferContext gl(16, 16);
  ASSERT_TRUE(gl.ready());
  const auto error_after = [](auto call) {
    call();
    return glGetError();
  };
  EXPECT_EQ(error_after([] { glEnable(0x9999); }), static_cast<GLenum>(GL_INVALID_ENUM));
  EXPECT_EQ(error_after([] {
              glDrawElements(GL_TRIANGLES, 3, 0x1405 /* GL_UNSIGNED_INT: not in GL ES 1.1 */, nullptr);
            }),
            static_cast<GLenum>(GL_INVALID_ENUM));
  EXPECT_EQ(error_after([] { glDrawArrays(0x20, 0, 3); }), static_cast<GLenum>(GL_INVALID_ENUM));
  EXPECT_EQ(error_after([] {
              glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, -1, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
            }),
            static_cast<GLenum>(GL_INVALID_VALUE));
  EXPECT_EQ(error_after(
                [] { glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 6, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr); }),
            static_cast<GLenum>(GL_INVALID_VALUE))
      << "GL ES 1.1 textures are powers of two";
  EXPECT_EQ(error_after(
                [] { glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr); }),
            static_cast<GLenum>(GL_INVALID_OPERATION));
  EXPECT_EQ(error_after([] {
              glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1 << 20, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
            }),
            static_cast<GLenum>(GL_INVALID_VALUE))
      << "an absurd size is refused before anything is allocated";
  EXPECT_EQ(error_after([] { glLightf(GL_LIGHT0 + 8, GL_SPOT_CUTOFF, 10.0f); }),
            static_cast<GLenum>(GL_INVALID_ENUM));
  EXPECT_EQ(error_after([] { glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 120.0f); }),
            static_cast<GLenum>(GL_INVALID_VALUE));
  EXPECT_EQ(error_after([] { glMaterialf(GL_FRONT, GL_SHININESS, 10.0f); }),
            static_cast<GLenum>(GL_INVALID_ENUM))
      << "GL ES 1.1 materials are set for GL_FRONT_AND_BACK";
  EXPECT_EQ(error_after([] { glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 200.0f); }),
            static_cast<GLenum>(GL_INVALID_VALUE));
  EXPECT_EQ(error_after([] { glVertexPointer(5, GL_FLOAT, 0, nullptr); }),
            static_cast<GLenum>(GL_INVALID_VALUE));
  EXPECT_EQ(error_after([] { glVertexPointer(3, GL_UNSIGNED_BYTE, 0, nullptr); }),
            static_cast<GLenum>(GL_INVALID_ENUM));
  EXPECT_EQ(error_after([] { glViewport(0, 0, -1, 4); }), static_cast<GLenum>(GL_INVALID_VALUE));
  EXPECT_EQ(error_after([] { glFrustumf(-1, 1, -1, 1, 0, 10); }), static_cast<GLenum>(GL_INVALID_VALUE));
  EXPECT_EQ(error_after([] { glBufferData(GL_ARRAY_BUFFER, 4, nullptr, GL_STATIC_DRAW); }),
            static_cast<GLenum>(GL_INVALID_OPERATION))
      << "no buffer bound";
  // What the rasterizer does not do is refused, not drawn wrongly.
  EXPECT_EQ(error_after([] { glEnable(GL_POINT_SMOOTH); }), static_cast<GLenum>(GL_INVALID_ENUM));
  EXPECT_EQ(error_after([] { glEnable(GL_CLIP_PLANE0 + 5); }), static_cast<GLenum>(GL_NO_ERROR));
  EXPECT_EQ(error_after([] { glEnable(GL_CLIP_PLANE0 + 6); }), static_cast<GLenum>(GL_INVALID_ENUM));
  EXPECT_EQ(error_after([] { glEnable(GL_COLOR_LOGIC_OP); }), static_cast<GLenum>(GL_NO_ERROR));
  EXPECT_EQ(error_after([] { glEnable(GL_POLYGON_OFFSET_FILL); }), static_cast<GLenum>(GL_NO_ERROR));
  EXPECT_EQ(error_after([] { glEnable(GL_FOG); }), static_cast<GLenum>(GL_NO_ERROR));
  EXPECT_EQ(error_after([] { glEnable(GL_ALPHA_TEST); }), static_cast<GLenum>(GL_NO_ERROR));
  // GL ES 1.1 table 4.1: GL_SRC_COLOR is a destination factor only, GL_DST_COLOR a source one.
  EXPECT_EQ(error_after([] { glBlendFunc(GL_SRC_COLOR, GL_ZERO); }), static_cast<GLenum>(GL_INVALID_ENUM));
  EXPECT_EQ(error_after([] { glBlendFunc(GL_ONE, GL_DST_COLOR); }), static_cast<GLenum>(GL_INVALID_ENUM));
  EXPECT_EQ(error_after([] { glBlendFunc(GL_ONE, GL_SRC_ALPHA_SATURATE); }),
            static_cast<GLenum>(GL_INVALID_ENUM));
  EXPECT_EQ(error_after([] { glBlendFunc(GL_DST_COLOR, GL_SRC_COLOR); }), static_cast<GLenum>(GL_NO_ERROR));
  EXPECT_EQ(error_after([] { glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE); }),
            static_cast<GLenum>(GL_INVALID_ENUM));
  EXPECT_EQ(error_after([] { glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD); }),
            static_cast<GLenum>(GL_NO_ERROR));
  EXPECT_EQ(error_after([] { glDisable(GL_POINT_SMOOTH); }), static_cast<GLenum>(GL_NO_ERROR));
  EXPECT_EQ(error_after([] { glDisable(GL_CLIP_PLANE0 + 5); }), static_cast<GLenum>(GL_NO_ERROR));
  EXPECT_EQ(error_after([] { glDisable(GL_COLOR_LOGIC_OP); }), static_cast<GLenum>(GL_NO_ERROR));
}

TEST(Gles1State, QueriesAnswerWhatProgramsAsk) {
  PbufferContext gl(40, 30);
  ASSERT_TRUE(gl.ready());
  EXPECT_STREQ(reinterpret_cast<const char*>(glGetString(GL_VERSION)), "OpenGL ES-CM 1.1");
  std::array<GLint, 4> viewport{};
  glGetIntegerv(GL_VIEWPORT, viewport.data());
  EXPECT_EQ(viewport, (std::array<GLint, 4>{0, 0, 40, 30})) << "the first surface's size";
  GLint lights = 0;
  glGetIntegerv(GL_MAX_LIGHTS, &lights);
  EXPECT_EQ(lights, 8);
  GLint format = 0, type = 0;
  glGetIntegerv(GL_IMPLEMENTATION_COLOR_READ_FORMAT_OES, &format);
  glGetIntegerv(GL_IMPLEMENTATION_COLOR_READ_TYPE_OES, &type);
  EXPECT_EQ(format, GL_RGBA);
  EXPECT_EQ(type, GL_UNSIGNED_BYTE);
  glEnable(GL_LIGHT3);
  EXPECT_EQ(glIsEnabled(GL_LIGHT3), GL_TRUE);
  GLboolean enabled = GL_FALSE;
  glGetBooleanv(GL_LIGHT3, &enabled);
  EXPECT_EQ(enabled, GL_TRUE);
  glColor4f(1.0f, 0.5f, 0.0f, 1.0f);
  std::array<GLint, 4> color{};
  glGetIntegerv(GL_CURRENT_COLOR, color.data());
  EXPECT_EQ(color[0], 2147483647) << "colours map [0, 1] onto the integer range";
  std::array<GLfixed, 4> fixed{};
  glGetFixedv(GL_CURRENT_COLOR, fixed.data());
  EXPECT_EQ(fixed[1], 0x8000);
  // A light position is stored in eye space, with the modelview current when it was given.
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -5.0f);
  const GLfloat position[] = {1.0f, 0.0f, 0.0f, 1.0f};
  glLightfv(GL_LIGHT1, GL_POSITION, position);
  std::array<GLfloat, 4> stored{};
  glGetLightfv(GL_LIGHT1, GL_POSITION, stored.data());
  EXPECT_FLOAT_EQ(stored[2], -5.0f);
  glGetIntegerv(0x7777, color.data());
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
  // A generated name is not an object until it is bound.
  GLuint texture = 0, buffer = 0;
  glGenTextures(1, &texture);
  glGenBuffers(1, &buffer);
  EXPECT_EQ(glIsTexture(texture), GL_FALSE);
  EXPECT_EQ(glIsBuffer(buffer), GL_FALSE);
  glBindTexture(GL_TEXTURE_2D, texture);
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  EXPECT_EQ(glIsTexture(texture), GL_TRUE);
  EXPECT_EQ(glIsBuffer(buffer), GL_TRUE);
  GLuint second = 0;
  glGenTextures(1, &second);
  EXPECT_NE(second, texture);
  glDeleteTextures(1, &texture);
  EXPECT_EQ(glIsTexture(texture), GL_FALSE);
}

TEST(Gles1State, FixedPointEntryPointsAgreeWithTheFloatOnes) {
  PbufferContext gl(16, 16);
  ASSERT_TRUE(gl.ready());
  const auto modelview = [] {
    std::array<GLfloat, 16> m{};
    glGetFloatv(GL_MODELVIEW_MATRIX, m.data());
    return m;
  };
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(1.5f, -2.0f, 0.25f);
  glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
  glScalef(2.0f, 2.0f, 2.0f);
  const std::array<GLfloat, 16> from_floats = modelview();
  glLoadIdentity();
  glTranslatex(0x18000, -0x20000, 0x4000);
  glRotatex(30 << 16, 0, 0, 1 << 16);
  glScalex(2 << 16, 2 << 16, 2 << 16);
  const std::array<GLfloat, 16> from_fixed = modelview();
  for (size_t i = 0; i < 16; ++i) EXPECT_NEAR(from_floats[i], from_fixed[i], 1e-5f) << i;
  glTexEnvx(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);  // enums pass as they are
  GLint mode = 0;
  glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &mode);
  EXPECT_EQ(mode, GL_REPLACE);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

}  // namespace
}  // namespace gazelight::gles1::test
