// Drawing through libGLESv1_CM: clears, GL's window coordinates (origin at the bottom left),
// the colour mask, the alpha test, points and lines, depth, blending, culling with either front face, flat
// shading, textures of every base format with GL's environment results, and draws that reach beyond their
// arrays refused without a read out of bounds.
#include <array>
#include <cstdlib>

#include "gles1_test_support.hpp"

namespace gazelight::gles1::test {
namespace {

constexpr int kSize = 32;

/// glOrthof over the surface's pixels: a vertex at (x, y) lands at window point (x, y).
void ortho_pixels() {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrthof(0, kSize, 0, kSize, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

void ortho_unit() {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrthof(-1, 1, -1, 1, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

/// A quad over x, y in [x0, x1] × [y0, y1] at depth z, counter-clockwise, as two triangles.
void quad(float x0, float y0, float x1, float y1, float z = 0.0f) {
  const GLfloat v[] = {x0, y0, z, x1, y0, z, x1, y1, z, x0, y0, z, x1, y1, z, x0, y1, z};
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, v);
  glDrawArrays(GL_TRIANGLES, 0, 6);
}

bool near(const std::array<uint8_t, 4>& p, int r, int g, int b, int tolerance = 1) {
  return std::abs(p[0] - r) <= tolerance && std::abs(p[1] - g) <= tolerance &&
         std::abs(p[2] - b) <= tolerance;
}

TEST(Gles1Draw, ClearsAndDrawsInGlWindowCoordinates) {
  PbufferContext gl(kSize, kSize);
  ASSERT_TRUE(gl.ready());
  glClearColor(0.0f, 0.0f, 1.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  EXPECT_TRUE(near(gl.pixel(5, 5), 0, 0, 255));
  ortho_unit();
  glColor4f(1.0f, 0.0f, 0.0f, 1.0f);
  // The bottom half of the window: GL's y grows upwards.
  quad(-1.0f, -1.0f, 1.0f, -0.01f);
  EXPECT_TRUE(near(gl.pixel(16, 4), 255, 0, 0));
  EXPECT_TRUE(near(gl.pixel(16, 28), 0, 0, 255));
  // A viewport of the left half.
  glViewport(0, 0, kSize / 2, kSize);
  glColor4f(0.0f, 1.0f, 0.0f, 1.0f);
  quad(-1.0f, -1.0f, 1.0f, 1.0f);
  EXPECT_TRUE(near(gl.pixel(4, 28), 0, 255, 0));
  EXPECT_TRUE(near(gl.pixel(28, 28), 0, 0, 255));
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST(Gles1Draw, TheColourMaskHoldsForClearsAndDraws) {
  PbufferContext gl(kSize, kSize);
  ASSERT_TRUE(gl.ready());
  glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
  glClear(GL_COLOR_BUFFER_BIT);
  glColorMask(GL_TRUE, GL_FALSE, GL_FALSE, GL_TRUE);
  glClearColor(1.0f, 1.0f, 1.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  const std::array<uint8_t, 4> cleared = gl.pixel(3, 3);
  EXPECT_TRUE(near(cleared, 255, 102, 153)) << "red from the second clear, green and blue from the first";
  EXPECT_EQ(cleared[3], 0) << "alpha from the second clear";
  ortho_unit();
  glColorMask(GL_FALSE, GL_TRUE, GL_FALSE, GL_FALSE);
  glColor4f(0.0f, 0.0f, 0.0f, 1.0f);
  quad(-1.0f, -1.0f, 0.0f, 1.0f);  // the left half
  EXPECT_TRUE(near(gl.pixel(4, 16), 255, 0, 153)) << "only green drawn";
  EXPECT_EQ(gl.pixel(4, 16)[3], 0);
  EXPECT_TRUE(near(gl.pixel(28, 16), 255, 102, 153)) << "outside the quad";
  GLboolean mask[4] = {};
  glGetBooleanv(GL_COLOR_WRITEMASK, mask);
  EXPECT_EQ(mask[0], GL_FALSE);
  EXPECT_EQ(mask[1], GL_TRUE);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST(Gles1Draw, TheAlphaTestDiscardsBeforeDepthIsWritten) {
  PbufferContext gl(kSize, kSize);
  ASSERT_TRUE(gl.ready());
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  ortho_unit();
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_ALPHA_TEST);
  glAlphaFunc(GL_GEQUAL, 0.5f);
  // glOrthof(-1, 1, -1, 1, -1, 1): larger z is nearer. A near, transparent quad is discarded ...
  glColor4f(1.0f, 0.0f, 0.0f, 0.25f);
  quad(-1.0f, -1.0f, 1.0f, 1.0f, 0.5f);
  EXPECT_TRUE(near(gl.pixel(16, 16), 0, 0, 0));
  // ... so a farther, opaque one is drawn.
  glColor4f(0.0f, 1.0f, 0.0f, 1.0f);
  quad(-1.0f, -1.0f, 1.0f, 1.0f, -0.5f);
  EXPECT_TRUE(near(gl.pixel(16, 16), 0, 255, 0));
  EXPECT_EQ(glIsEnabled(GL_ALPHA_TEST), GL_TRUE);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

int pixels_not_black(const PbufferContext& gl) {
  int count = 0;
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      if (!near(gl.pixel(x, y), 0, 0, 0)) ++count;
    }
  }
  return count;
}

TEST(Gles1Draw, PointsAndLinesCoverGlsPixelsUnculled) {
  PbufferContext gl(kSize, kSize);
  ASSERT_TRUE(gl.ready());
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  ortho_pixels();
  glEnable(GL_CULL_FACE);
  glCullFace(GL_FRONT_AND_BACK);  // culls polygons only
  glEnableClientState(GL_VERTEX_ARRAY);
  glColor4f(1.0f, 1.0f, 1.0f, 1.0f);

  // A size-3 point on a pixel centre covers 3 × 3 pixels.
  const GLfloat point[] = {8.5f, 8.5f};
  glPointSize(3.0f);
  glVertexPointer(2, GL_FLOAT, 0, point);
  glDrawArrays(GL_POINTS, 0, 1);
  EXPECT_EQ(pixels_not_black(gl), 9);
  EXPECT_TRUE(near(gl.pixel(7, 9), 255, 255, 255)) << "GL (7, 9): the square's corner";

  // A point whose vertex is outside the clip volume is dropped whole, however large.
  const GLfloat outside[] = {-0.5f, 20.5f};
  glPointSize(9.0f);
  glVertexPointer(2, GL_FLOAT, 0, outside);
  glDrawArrays(GL_POINTS, 0, 1);
  EXPECT_EQ(pixels_not_black(gl), 9);

  // A line loop along pixel rows and columns: each side's pixels from its start up to its end,
  // every corner once — the perimeter of a 6 × 4 rectangle of pixel centres.
  glClear(GL_COLOR_BUFFER_BIT);
  const GLfloat loop[] = {10.5f, 10.5f, 16.5f, 10.5f, 16.5f, 14.5f, 10.5f, 14.5f};
  glVertexPointer(2, GL_FLOAT, 0, loop);
  glDrawArrays(GL_LINE_LOOP, 0, 4);
  EXPECT_EQ(pixels_not_black(gl), 2 * 6 + 2 * 4);
  EXPECT_TRUE(near(gl.pixel(10, 10), 255, 255, 255));
  EXPECT_TRUE(near(gl.pixel(13, 12), 0, 0, 0)) << "inside the loop";

  // A strip of three vertices is two segments; the same points as GL_LINES are one.
  glClear(GL_COLOR_BUFFER_BIT);
  const GLfloat strip[] = {2.5f, 2.5f, 12.5f, 2.5f, 12.5f, 7.5f};
  glVertexPointer(2, GL_FLOAT, 0, strip);
  glDrawArrays(GL_LINE_STRIP, 0, 3);
  EXPECT_EQ(pixels_not_black(gl), 10 + 5);
  glClear(GL_COLOR_BUFFER_BIT);
  glDrawArrays(GL_LINES, 0, 3);
  EXPECT_EQ(pixels_not_black(gl), 10);
  glPointSize(1.0f);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST(Gles1Draw, UserClipPlanesCutTrianglesLinesAndPoints) {
  PbufferContext gl(kSize, kSize);
  ASSERT_TRUE(gl.ready());
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  ortho_pixels();
  const GLfloat keep_left[] = {-1.0f, 0.0f, 0.0f, 12.0f};  // x ≤ 12, in eye coordinates
  glClipPlanef(GL_CLIP_PLANE0 + 3, keep_left);
  glEnable(GL_CLIP_PLANE0 + 3);
  glEnableClientState(GL_VERTEX_ARRAY);
  glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
  const GLfloat square[] = {0, 0, kSize, 0, kSize, kSize, 0, kSize};
  glVertexPointer(2, GL_FLOAT, 0, square);
  glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
  EXPECT_EQ(pixels_not_black(gl), 12 * kSize) << "columns 0 to 11";

  glClear(GL_COLOR_BUFFER_BIT);
  const GLfloat row[] = {0.2f, 5.5f, 30.2f, 5.5f};
  glVertexPointer(2, GL_FLOAT, 0, row);
  glDrawArrays(GL_LINES, 0, 2);
  EXPECT_EQ(pixels_not_black(gl), 12) << "the row's pixels up to the plane";

  glClear(GL_COLOR_BUFFER_BIT);
  const GLfloat points[] = {4.5f, 4.5f, 20.5f, 4.5f};
  glVertexPointer(2, GL_FLOAT, 0, points);
  glDrawArrays(GL_POINTS, 0, 2);
  EXPECT_EQ(pixels_not_black(gl), 1) << "the point past the plane is dropped";
  EXPECT_TRUE(near(gl.pixel(4, 4), 255, 255, 255));

  glDisable(GL_CLIP_PLANE0 + 3);
  glClear(GL_COLOR_BUFFER_BIT);
  glDrawArrays(GL_POINTS, 0, 2);
  EXPECT_EQ(pixels_not_black(gl), 2);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST(Gles1Draw, DepthBlendCullAndFlatShading) {
  PbufferContext gl(kSize, kSize);
  ASSERT_TRUE(gl.ready());
  glClearColor(0, 0, 0, 1);
  glClearDepthf(1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  ortho_unit();
  glEnable(GL_DEPTH_TEST);
  glColor4f(1, 0, 0, 1);
  quad(-1, -1, 1, 1, 0.5f);  // nearer: the eye looks down −z
  glColor4f(0, 1, 0, 1);
  quad(-1, -1, 1, 1, -0.5f);  // farther: hidden
  EXPECT_TRUE(near(gl.pixel(16, 16), 255, 0, 0));
  glDepthFunc(GL_ALWAYS);
  quad(-1, -1, 0, 1, -0.5f);
  EXPECT_TRUE(near(gl.pixel(8, 16), 0, 255, 0));
  // Each depth function against a stored depth of 0.5 (z = 0): the pixel turns white where it passes.
  struct DepthCase {
    GLenum func;
    float z;  // window depth (1 − z) / 2: z 0.5 is nearer than the stored 0.5, z −0.5 farther
    bool passes;
  };
  const DepthCase depth_cases[] = {
      {GL_NEVER, 0.0f, false},    {GL_LESS, 0.0f, false},    {GL_LESS, 0.5f, true},
      {GL_EQUAL, 0.0f, true},     {GL_EQUAL, 0.5f, false},   {GL_LEQUAL, 0.0f, true},
      {GL_LEQUAL, -0.5f, false},  {GL_GREATER, -0.5f, true}, {GL_GREATER, 0.0f, false},
      {GL_NOTEQUAL, 0.0f, false}, {GL_NOTEQUAL, 0.5f, true}, {GL_GEQUAL, 0.0f, true},
      {GL_GEQUAL, 0.5f, false},   {GL_ALWAYS, -0.5f, true}};
  for (const DepthCase& d : depth_cases) {
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDepthFunc(GL_ALWAYS);
    glColor4f(0, 0, 0, 1);
    quad(-1, -1, 1, 1, 0.0f);  // depth 0.5 everywhere
    glDepthMask(GL_FALSE);
    glDepthFunc(d.func);
    glColor4f(1, 1, 1, 1);
    quad(-1, -1, 1, 1, d.z);
    glDepthMask(GL_TRUE);
    EXPECT_EQ(near(gl.pixel(16, 16), 255, 255, 255), d.passes) << "depth function 0x" << std::hex << d.func;
  }
  glDepthFunc(GL_LESS);
  glDisable(GL_DEPTH_TEST);
  glColor4f(1, 0, 0, 1);
  quad(-1, -1, 1, 1);
  // Alpha blending over red: half green.
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glColor4f(0, 0, 1, 0.5f);
  quad(0, -1, 1, 1);
  const std::array<uint8_t, 4> blended = gl.pixel(24, 16);
  EXPECT_NEAR(blended[0], 128, 2);
  EXPECT_NEAR(blended[2], 128, 2);
  glDisable(GL_BLEND);
  // Culling: a clockwise quad is a back face with the default front face, a front face with GL_CW.
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_CULL_FACE);
  const GLfloat clockwise[] = {-1, -1, 0, -1, 1, 0, 1, 1, 0};
  glVertexPointer(3, GL_FLOAT, 0, clockwise);
  glColor4f(1, 1, 0, 1);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  EXPECT_TRUE(near(gl.pixel(4, 20), 0, 0, 0)) << "culled";
  glFrontFace(GL_CW);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  EXPECT_TRUE(near(gl.pixel(4, 20), 255, 255, 0)) << "a front face once GL_CW";
  glDisable(GL_CULL_FACE);
  glFrontFace(GL_CCW);
  // Flat shading takes the last vertex's colour for the whole triangle.
  glClear(GL_COLOR_BUFFER_BIT);
  glShadeModel(GL_FLAT);
  const GLfloat triangle[] = {-1, -1, 0, 1, -1, 0, -1, 1, 0};
  const GLfloat colors[] = {1, 0, 0, 1, 0, 1, 0, 1, 0, 0, 1, 1};
  glEnableClientState(GL_COLOR_ARRAY);
  glColorPointer(4, GL_FLOAT, 0, colors);
  glVertexPointer(3, GL_FLOAT, 0, triangle);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  EXPECT_TRUE(near(gl.pixel(3, 3), 0, 0, 255));
  EXPECT_TRUE(near(gl.pixel(20, 3), 0, 0, 255));
  glDisableClientState(GL_COLOR_ARRAY);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// GL ES 1.1 table 3.15: REPLACE and MODULATE for each base format, over a fragment colour of
// (0.5, 1, 0.5, 0.5) blended onto black, so that the resulting alpha shows in the colour.
TEST(Gles1Draw, TextureEnvironmentsFollowGlForEveryBaseFormat) {
  PbufferContext gl(kSize, kSize);
  ASSERT_TRUE(gl.ready());
  ortho_unit();
  GLuint name = 0;
  glGenTextures(1, &name);
  glBindTexture(GL_TEXTURE_2D, name);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glEnable(GL_TEXTURE_2D);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  const GLfloat uv[] = {0, 0, 1, 0, 1, 1, 0, 0, 1, 1, 0, 1};
  glEnableClientState(GL_TEXTURE_COORD_ARRAY);
  glTexCoordPointer(2, GL_FLOAT, 0, uv);
  struct Case {
    GLenum format;
    std::array<uint8_t, 4> texel;  // only the format's components are uploaded
    GLenum mode;
    // Expected colour after blending onto black: C·A.
    int r, g, b;
  };
  // Fragment (0.5, 1, 0.5, 0.5). Texel values 0.8 (204) and alpha 0.6 (153).
  const Case cases[] = {
      {GL_RGBA, {204, 0, 102, 153}, GL_REPLACE, 122, 0, 61},              // C = Ct, A = At
      {GL_RGBA, {204, 0, 102, 153}, GL_MODULATE, 31, 0, 15},              // C = CfCt, A = AfAt
      {GL_RGB, {204, 0, 102, 0}, GL_REPLACE, 102, 0, 51},                 // C = Ct, A = Af
      {GL_LUMINANCE, {204, 0, 0, 0}, GL_REPLACE, 102, 102, 102},          // C = Lt, A = Af
      {GL_LUMINANCE, {204, 0, 0, 0}, GL_MODULATE, 51, 102, 51},           // C = CfLt, A = Af
      {GL_LUMINANCE_ALPHA, {204, 153, 0, 0}, GL_REPLACE, 122, 122, 122},  // C = Lt, A = At
      {GL_ALPHA, {153, 0, 0, 0}, GL_MODULATE, 38, 77, 38},                // C = Cf, A = AfAt
  };
  for (const Case& c : cases) {
    glTexImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(c.format), 1, 1, 0, c.format, GL_UNSIGNED_BYTE,
                 c.texel.data());
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, static_cast<GLint>(c.mode));
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor4f(0.5f, 1.0f, 0.5f, 0.5f);
    quad(-1, -1, 1, 1);
    const std::array<uint8_t, 4> p = gl.pixel(16, 16);
    EXPECT_TRUE(near(p, c.r, c.g, c.b, 3))
        << "format 0x" << std::hex << c.format << " mode 0x" << c.mode << std::dec << ": got " << int(p[0])
        << " " << int(p[1]) << " " << int(p[2]);
  }
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  glDeleteTextures(1, &name);
}

TEST(Gles1Draw, DrawsBeyondTheirArraysAreRefusedWithoutReadingOutOfBounds) {
  PbufferContext gl(kSize, kSize);
  ASSERT_TRUE(gl.ready());
  ortho_unit();
  const GLfloat v[] = {-1, -1, 0, 1, -1, 0, -1, 1, 0};
  GLuint buffer = 0;
  glGenBuffers(1, &buffer);
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  glBufferData(GL_ARRAY_BUFFER, sizeof v, v, GL_STATIC_DRAW);
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, nullptr);  // offset 0 in the buffer
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  const GLushort beyond[] = {0, 1, 60000};
  glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_SHORT, beyond);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
  glDrawArrays(GL_TRIANGLES, 1, 3);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
  glColor4f(1, 1, 1, 1);
  glDrawArrays(GL_TRIANGLES, 0, 3);  // within the buffer
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  EXPECT_TRUE(near(gl.pixel(4, 4), 255, 255, 255));
  glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_SHORT, nullptr);  // no element buffer, no indices
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
  glDeleteBuffers(1, &buffer);
  glDrawArrays(GL_TRIANGLES, 0, 3);  // the array's buffer is gone
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
}

}  // namespace
}  // namespace gazelight::gles1::test
